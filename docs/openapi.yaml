openapi: 3.0.3
info:
  title: KBH robot control unit API (kbh serve)
  version: 0.1.0
  description: |
    The HTTP API of `kbh serve`: the robot runs continuously and HRI panels
    reach it over the network. JSON in and out, field names in snake_case.
    Log in with POST /api/login and send the token on every other call as
    `Authorization: Bearer TOKEN` (the event stream also takes `?token=`).
    Every action is put to the Policy-Base's access policy (access_policy.P)
    for the logged-in user; a refusal is 403 and names the rule that refused.

    Request bodies are JSON objects read strictly: unknown fields, wrong types
    (no coercion of text to numbers or booleans), trailing text, an empty body
    or `null` are 400. A body larger than 16384 bytes is 413.

    Every failure is one ErrorView `{"error": SENTENCE, "rule"?: NAME}` and
    changes nothing. Unknown endpoints, and methods a path does not have, are
    404 with an ErrorView ("Endpoint METHOD PATH not found"). An unexpected
    failure inside the server is 500 with an ErrorView, and an Executive
    Supervisor that does not answer within 30 s (or has shut down) is 503 with an ErrorView;
    neither is listed per operation, because no operation is meant to give
    them.
servers:
  - url: http://127.0.0.1:8080
    description: the default of `kbh serve` (--bind 127.0.0.1 --port 8080)
security:
  - bearerAuth: []
tags:
  - name: session
  - name: requests
  - name: robot
  - name: world
  - name: users
  - name: facts
  - name: events

paths:
  /api/health:
    get:
      tags: [session]
      operationId: health
      summary: Whether the server runs, and which setting it serves
      security: []
      responses:
        '200':
          description: The server runs and its data folder takes writes.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
        '503':
          description: |
            The server runs but its data folder does not take writes (a full
            disk, read-only files): no request is taken until it does; the
            brake still works. The sentence says why.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

  /api/login:
    post:
      tags: [session]
      operationId: login
      summary: Log in and get a bearer token
      description: |
        The role comes from the Policy-Base (access_policy:role/2) at each
        log-in. A failed log-in is slowed down (200 ms per failure in a row);
        after 5 failures in a row the account is locked for 5 minutes, and
        while it is locked even the right secret gets 429. Each attempt is
        counted before its secret is checked, so no more than 5 wrong secrets
        in a row are ever checked, however many arrive at once. A user id
        with no account is counted and locked the same way and gets the same
        answers (401, then 429 with the same sentence), so the answers do not
        tell which accounts exist. The manager lifts a lock by setting a new
        secret.

        The body must be sent as `Content-Type: application/json` (else 415),
        so that a web page of another site, which may post text/plain or a
        form without asking, cannot post log-ins to lock staff out. At most
        30 refused log-ins a minute are written to the audit log one by one;
        the rest are counted in one line.

        Known fault: a secret longer than 72 bytes (UTF-8) is not answered
        401 but 500, because bcrypt refuses to check it.
      security: []
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/LoginBody'}
      responses:
        '200':
          description: Logged in.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/LoginReply'}
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          description: Wrong user or secret (the same answer for an unknown user).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '403':
          description: The secret is right but the Policy-Base gives the user no role.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '413':
          $ref: '#/components/responses/TooLarge'
        '415':
          description: The body is not sent as application/json.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '429':
          description: |
            Log-ins for this user id are locked after 5 failed ones in a row
            (for 5 minutes); an id with no account answers the same.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

  /api/logout:
    post:
      tags: [session]
      operationId: logout
      summary: End this session (the token stops working)
      description: A body, if any, is ignored.
      responses:
        '204':
          description: Logged out.
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/me:
    get:
      tags: [session]
      operationId: me
      summary: Who the token belongs to, and what they may do
      description: |
        `may` lists what the access policy lets this user do, each asked as the
        action itself would be asked (the Executive Supervisor's door for the
        robot commands), so that a panel offers only those actions.
      responses:
        '200':
          description: The session's user, role and permitted actions.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Me'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/requests:
    post:
      tags: [requests]
      operationId: submitRequest
      summary: Ask the robot for a service
      description: |
        Checked in this order: the token (401); the body (400: malformed JSON,
        unknown or wrongly typed fields, no `service` or no `for`; in the
        hospital no `from` or `to`, or an `item`; in the office no `item`
        with a `category`, or a `from` or `to`); the service must be one the
        setting offers (else 422, before the access policy); the access
        policy (403, `rule` names the rule, e.g. category_may_request or
        patients_ask_for_themselves); then the Policy-Base's intake (422, e.g.
        an unknown place or person). On 201 the request is in the data
        folder's journal.

        A user may have as many requests outstanding at once as the access
        policy's max_outstanding/2 gives their role (the bundled hospital:
        a patient 5; staff no limit); one more is 429 with `rule`
        max_outstanding. With an `Idempotency-Key` the post is made once:
        a retry with the same key and the same body (also after a restart)
        gets the 201 of the first again, with the header
        `Idempotent-Replayed: true`, and makes no new request; the same key
        with another body is 422. A key whose post was refused is not kept.
      parameters:
        - name: Idempotency-Key
          in: header
          required: false
          description: The client's own name for this post, 1 to 100 visible ASCII characters (a UUID); per user.
          schema: {type: string, minLength: 1, maxLength: 100, pattern: '^[!-~]+$'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/NewRequest'}
      responses:
        '201':
          description: Accepted; the request in its first state, `accepted`.
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/RequestView'
                  - type: object
                    properties:
                      state:
                        type: string
                        enum: [accepted]
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '413':
          $ref: '#/components/responses/TooLarge'
        '422':
          description: The Policy-Base refuses the request as invalid (no such service, place or person...), or the Idempotency-Key came with another body.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '429':
          description: The caller has as many requests outstanding as the access policy's max_outstanding/2 lets their role; `rule` is max_outstanding.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
    get:
      tags: [requests]
      operationId: listRequests
      summary: The requests the caller may see, by id
      description: |
        Every request of the data folder (this and earlier runs) that the
        access policy's see/2 lets the caller see: staff see all, a patient
        the ones made by or for them. A confidential item's category reads
        "confidential" for who may not see it.
      responses:
        '200':
          description: The requests, by id.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/RequestView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/requests/{id}/cancel:
    post:
      tags: [requests]
      operationId: cancelRequest
      summary: Withdraw an outstanding request
      description: |
        Decided by the Policy-Base's may_cancel/2 (403 names it). 404 for a
        request the caller may not see, and for one that is not in this
        run's supervisor (e.g. one finished before a restart). A body, if any,
        is ignored. On a database that robot processes share, any process
        withdraws any request: one no robot holds in the database, one another
        process's robot holds through that process (asked through the
        database; its cancellation policy decides, and its answer is the reply).
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: Cancelled; the request, state `cancelled`.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/RequestView'}
        '400':
          description: The id is not a whole number from 1.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: The request is no longer outstanding (completed, failed or cancelled); on a shared database
            also a request being handed to its robot, or taken by one as it was withdrawn (ask again).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '503':
          description: On a shared database, the process of the robot that holds the request did not answer within
            3 s; the request is not withdrawn and the question is no longer asked.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

  /api/requests/{id}/received:
    post:
      tags: [requests]
      operationId: confirmHandOver
      summary: Confirm the hand-over the robot waits at
      description: |
        The console's `received ID`. When the server runs with
        `--handovers confirmed`, the robot waits at each hand-over the
        Policy-Base names (handover_policy:handover_wait/3) until someone
        confirms it, then drives on; without a confirmation in time the
        Policy-Base's failure action follows. Whoever may see the request may
        confirm it. A body, if any, is ignored.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: Confirmed; the request as it stands (the robot drives on).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/RequestView'}
        '400':
          description: The id is not a whole number from 1.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: The robot is not waiting at a hand-over of this request now.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

  /api/plan:
    get:
      tags: [robot]
      operationId: plan
      summary: The plan in force and the visits still ahead
      description: |
        Access policy action see_plan (staff only in the hospital). A fleet
        gives each robot's plan in `robots`; on a database that robot
        processes share, the other processes' robots' plans as each last
        wrote it (every 0.4 s).
      responses:
        '200':
          description: The plan.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/PlanView'}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/why:
    get:
      tags: [robot]
      operationId: why
      summary: The Policy-Base's explanation of the plan, one line a step
      description: |
        Access policy action see_plan. In a fleet each line names its robot
        ("r2: ..."); on a shared database the other processes' robots'
        explanations are as each last wrote them.
      responses:
        '200':
          description: The explanation.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Why'}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/robot:
    get:
      tags: [robot]
      operationId: robot
      summary: The supervisor's state, the robot's pose and what it does
      description: Any logged-in user.
      responses:
        '200':
          description: The robot.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/RobotView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/robots:
    get:
      tags: [robot]
      operationId: robots
      summary: Every robot the server drives, in the world file's order
      description: |
        Any logged-in user. One robot for a lone robot's world; on a world
        of several robots (a fleet, `kbh serve --world hospital-fleet`) each
        with its name, as GET /api/robot gives the first. On a database that
        robot processes share (`kbh serve --store postgresql://... --robot r1`)
        this process's robot first, then every other robot whose process
        reported within the lease (3 s), as that process last wrote it
        (every 0.4 s).
      responses:
        '200':
          description: The robots.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/RobotView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/robots/{name}/brake:
    post:
      tags: [robot]
      operationId: brakeRobot
      summary: Brake one robot of a fleet (a panel's per-robot brake)
      description: |
        Anyone logged in, as POST /api/robot/brake, which brakes every
        robot. The fleet hands what the braked robot has not begun to
        the others at its next step, as the fleet policy says (and the request
        under way where under_way_when_stopped/2 says so). `done` is false when
        the robot is braked already. On a shared database a robot of another
        process is braked by that process at its next round (within about
        0.4 s), and `message` is its answer ("r2: braked"); `done` is false,
        and `message` says so, when no answer came within 3 s.
      parameters:
        - {name: name, in: path, required: true, schema: {type: string}, description: 'The robot, as GET /api/robots names it.'}
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'

  /api/robots/{name}/release:
    post:
      tags: [robot]
      operationId: releaseRobot
      summary: Release the brake of one robot of a fleet
      description: |
        Access policy action release. The robot takes requests again; those
        that waited for a robot that may take them are decided again.
        `done` is false when the robot is not braked.
      parameters:
        - {name: name, in: path, required: true, schema: {type: string}, description: 'The robot, as GET /api/robots names it.'}
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'

  /api/robot/schedule:
    post:
      tags: [robot]
      operationId: schedule
      summary: Plan the outstanding requests (the Schedule button)
      description: |
        Access policy action schedule. 200 also when the Policy-Base refuses
        the plan: then `done` is false and `message` starts "not planned:".
        A body, if any, is ignored.
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/robot/reschedule:
    post:
      tags: [robot]
      operationId: reschedule
      summary: Plan again (the Reschedule button)
      description: Access policy action reschedule; as schedule otherwise.
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/robot/start:
    post:
      tags: [robot]
      operationId: start
      summary: Start the service loop (the Start Service button)
      description: |
        Access policy action start. In the hospital the service loop begins
        (and begins again after a server restart); in the office, which plans
        rounds, the waiting requests go out on a round. 200 also when nothing
        starts: then `done` is false and `message` starts "not started:".
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/robot/stop:
    post:
      tags: [robot]
      operationId: stop
      summary: Stop the service (the Stop Service button; it brakes the robot)
      description: |
        Access policy action stop. It brakes the robot as brake does; when
        the robot is braked already, `done` is false.
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/robot/brake:
    post:
      tags: [robot]
      operationId: brake
      summary: Emergency brake
      description: |
        Any logged-in user (rule anyone_may_brake); when the robot is braked
        already, `done` is false. Served on its own path ahead of every
        other request (two threads of its own; no body is read), so that
        slow or busy clients do not delay it. A fleet brakes every robot; on a
        database that robot processes share, this process's robot at once,
        then every other robot that reported within the lease, through its
        process (at its next round, about 0.4 s), and `message` gives each
        robot's answer ("r1: braked; r2: braked"); POST /api/robot/release
        likewise releases every robot.
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/robot/release:
    post:
      tags: [robot]
      operationId: release
      summary: Release the brake
      description: Access policy action release; when the robot is not braked, `done` is false.
      responses:
        '200':
          $ref: '#/components/responses/Command'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/people:
    get:
      tags: [world]
      operationId: people
      summary: The people the caller may see (a patient sees only themselves)
      responses:
        '200':
          description: The people.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/PersonView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/places:
    get:
      tags: [world]
      operationId: places
      summary: The places of the world
      description: Any logged-in user.
      responses:
        '200':
          description: The places.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/PlaceView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/world:
    get:
      tags: [world]
      operationId: world
      summary: The floor plan, for a map
      description: |
        The world the server runs: its bounds [min x, min y, max x, max y] in
        metres, the walls (centre, size, rotation), the places and the start
        point. The robot's pose comes with the event stream (`pose=1`). Any
        logged-in user.
      responses:
        '200':
          description: The floor plan.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/WorldView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/services:
    get:
      tags: [world]
      operationId: services
      summary: The services the caller may request (for themselves or others)
      description: Possibly empty (the manager orders nothing).
      responses:
        '200':
          description: The services.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/ServiceView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/form:
    get:
      tags: [world]
      operationId: form
      summary: The request form of the setting (its setting contract's form/1)
      description: Any logged-in user. The same for everyone; which services a user may name is GET /api/services.
      responses:
        '200':
          description: The form.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/FormView'}
        '401':
          $ref: '#/components/responses/Unauthorized'

  /api/audit:
    get:
      tags: [users]
      operationId: audit
      summary: The last lines of the audit log
      description: Access policy action manage_users (the manager).
      parameters:
        - name: last
          in: query
          required: false
          description: How many of the last lines, oldest first.
          schema:
            type: integer
            minimum: 1
            maximum: 10000
            default: 100
      responses:
        '200':
          description: The lines.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/AuditView'}
        '400':
          description: "`last` is not a whole number from 1 to 10000."
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/users:
    get:
      tags: [users]
      operationId: listUsers
      summary: The accounts, by id
      description: Access policy action manage_users.
      responses:
        '200':
          description: The accounts.
          content:
            application/json:
              schema:
                type: array
                items: {$ref: '#/components/schemas/UserView'}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
    post:
      tags: [users]
      operationId: addUser
      summary: Add an account
      description: |
        Access policy action manage_users, checked before the body is read.
        The id must be one the Policy-Base gives a role (access_policy:role/2):
        an account nobody could log in to is refused with 422, naming the ids
        it knows. (An account whose person is later removed from the stored
        facts stays, and its log-in gets 403.)
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/NewUser'}
      responses:
        '201':
          description: Added.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/UserAdded'}
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '409':
          description: There is a user with this id already.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
        '413':
          $ref: '#/components/responses/TooLarge'
        '422':
          description: The Policy-Base gives the id no role; the sentence names the ids it knows.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

  /api/users/{id}:
    delete:
      tags: [users]
      operationId: removeUser
      summary: Remove an account and end its sessions
      description: Access policy action manage_users.
      parameters:
        - $ref: '#/components/parameters/UserId'
      responses:
        '204':
          description: Removed.
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: The caller's own account.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

  /api/users/{id}/secret:
    put:
      tags: [users]
      operationId: setSecret
      summary: Set a secret (one's own, or as the manager anyone's)
      description: |
        manage_users is needed for another user's secret (403 before the body
        is read). One's own secret needs the one set now as `current` (400
        without it; 403 when it is wrong, or while log-ins of the account are
        locked): a token alone does not change its account's secret. A wrong
        `current` counts as a failed log-in. A secret on the list of common
        secrets is 400. Every session and event stream of that user ends, the
        caller's own too when it is their own secret; the failed log-ins and
        any lock are cleared.
        A `user` field in the body must name the same account as the path
        (else 400).
      parameters:
        - $ref: '#/components/parameters/UserId'
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SecretBody'}
      responses:
        '204':
          description: Set.
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/TooLarge'

  /api/facts:
    get:
      tags: [facts]
      operationId: listFacts
      summary: The Policy-Base facts the data folder keeps
      description: |
        The kinds of access_policy:stored_facts/3 (the hospital's
        user_facts:user/5, the office's person_facts:person/6 and
        room_facts:room/1), each a list of facts as Prolog text, in order.
        Imported from the Policy-Base folder at the first start; at every
        start they take the place of the folder's. Access policy action
        manage_users.
      responses:
        '200':
          description: Facts by kind.
          content:
            application/json:
              schema:
                type: object
                additionalProperties:
                  type: array
                  items: {type: string}
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'

  /api/facts/{module}/{name}/{key}:
    parameters:
      - {name: module, in: path, required: true, schema: {type: string}, example: user_facts}
      - {name: name, in: path, required: true, schema: {type: string}, example: user}
      - {name: key, in: path, required: true, schema: {type: string}, example: p06}
    put:
      tags: [facts]
      operationId: putFact
      summary: Add or replace one stored fact, in force at once
      description: |
        The fact is read by Prolog and must be a ground fact of the kind whose
        first argument is the key (else 422). It is stored, then put in force
        on the planner thread between two planning calls: the next plan,
        log-in and panel use it. Access policy action manage_users.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/FactBody'}
      responses:
        '200':
          description: Replaced a fact of the same key.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/FactReply'}
        '201':
          description: Added at the end.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/FactReply'}
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/TooLarge'
        '422':
          description: Not a fact of this kind, or its first argument is not the key.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}
    delete:
      tags: [facts]
      operationId: removeFact
      summary: Remove one stored fact, in force at once
      responses:
        '204':
          description: Removed.
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'

  /api/events:
    get:
      tags: [events]
      operationId: events
      summary: The timeline as Server-Sent Events
      description: |
        Every timeline event the caller may see, as `event: event`, `id: N`
        (its number in this run's timeline; numbering starts again after a
        restart) and `data: EVENT_JSON`. After the past events asked for, the
        server sends the comment `: connected as USER`, then each new event.
        An event naming a request goes to who may see that request (and, for
        a confidential item, its category: see_category); one naming none, by
        its kind (access_policy see_event). The token may come in the
        Authorization header or, since an EventSource cannot send headers, as
        `?token=` (used only when there is no Bearer header). The token is
        checked first (401), then the Accept header must name
        text/event-stream (406; a browser's EventSource sends it). These two
        checks run for any method on /api/events; a method other than GET
        that passes them is 404. The stream ends (after the comment `: the
        session has ended: log in again`) within 0.5 s of its session: a
        log-out, a new secret, a removed account (also by `kbh users` on the
        command line) or the token's expiry.

        An event the caller may not see comes as `event: changed`, `id: N`,
        `data: {}`: something happened that may change what the caller's
        lists show (a plan about another person's request schedules theirs
        too); the web panel, which does not poll, reads its lists again.

        Each panel has its own queue of 256 events; a panel that does not
        read loses the newest events past that (the others do not wait for
        it), and before the next event it gets `event: lost` with
        `data: {"lost": N, "message": SENTENCE}`: reload the requests.
      security:
        - bearerAuth: []
        - tokenQuery: []
      parameters:
        - name: pose
          in: query
          required: false
          description: |
            1 adds SSE events named `pose` ten times a second (real time): the
            robot's x, y, yaw_deg (in (-180, 180]), simulated t, the supervisor's
            state, service_started (as in GET /api/robot), the target place, the route the current leg follows ([[x, y], ...]) and
            the people walking ([[x, y], ...], no names); and `robots`: each robot
            (one for a lone robot, every robot of a fleet, the first being the one
            the fields above describe) with its name, t, x, y, yaw_deg, state,
            service_started, target and route. Other values: none.
          schema: {type: string, enum: ['1']}
        - name: since
          in: query
          required: false
          description: |
            Send the past events after number N first: 0 (the default) none of
            the past, -1 (or less) all of this run. Text that is not a whole
            number counts as 0.
          schema: {type: integer, format: int64, default: 0}
        - name: Last-Event-ID
          in: header
          required: false
          description: As `since`, and wins over it (an EventSource resuming).
          schema: {type: integer, format: int64}
      responses:
        '200':
          description: The stream; it stays open while its session holds.
          content:
            text/event-stream:
              schema:
                type: string
                description: 'Server-Sent Events; each data line is an Event (see components/schemas/Event).'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '406':
          description: The Accept header does not name text/event-stream.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ErrorView'}

components:
  securitySchemes:
    bearerAuth:
      type: http
      scheme: bearer
      description: The token of POST /api/login; it expires (--session-minutes, default 480).
    tokenQuery:
      type: apiKey
      in: query
      name: token
      description: The same token, for GET /api/events only.

  parameters:
    RequestId:
      name: id
      in: path
      required: true
      description: A request id (a whole number from 1).
      schema: {type: integer, format: int64, minimum: 1}
    UserId:
      name: id
      in: path
      required: true
      description: A user id.
      schema: {type: string}

  responses:
    BadRequest:
      description: The body is empty, null, not a JSON object, malformed, or has an unknown, missing or wrongly typed field.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ErrorView'}
    Unauthorized:
      description: No token, or an unknown or expired one.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ErrorView'}
    Forbidden:
      description: The access policy (or may_cancel/2) refuses; `rule` names the rule and the error sentence names it too.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ErrorView'}
    NotFound:
      description: There is no such thing that the caller may see.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ErrorView'}
    TooLarge:
      description: The body is larger than 16384 bytes.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ErrorView'}
    Command:
      description: The command was carried out, or `done` false and `message` says why not.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/CommandReply'}

  schemas:
    ErrorView:
      type: object
      description: Every error.
      required: [error]
      properties:
        error: {type: string, description: One sentence.}
        rule: {type: string, description: 'The Policy-Base rule that refused (403 only), e.g. category_may_request.'}

    Health:
      type: object
      required: [status, store, setting, title, contract, replanning, replaying]
      properties:
        status: {type: string, enum: [ok]}
        store: {type: string, enum: [ok], description: 'The data folder takes writes (when it does not, the answer is a 503 that says why).'}
        replaying: {type: integer, minimum: 0, description: 'Requests the last run left outstanding that are still to be planned again after a restart; 0 once the restart is over. The API and the brake answer meanwhile.'}
        setting: {type: string, description: 'The setting served, as its folder''s kbh_setting.P names it (hospital, office, ...).'}
        title: {type: string, description: 'How the panels name the place, e.g. "the hospital" (kbh_setting.P).'}
        contract:
          type: string
          enum: [requests, objects]
          description: 'The planning contract of the setting''s Policy-Base: requests name from and to; objects name an item for a receiver (kbh_setting.P).'
        replanning:
          type: string
          enum: [round, task_boundary]
          description: 'When the robot takes a new plan (the Task-Procedure Base''s replanning/1): round, when it sets off from its start (the office); task_boundary, at the end of the task under way (the hospital).'


    LoginBody:
      type: object
      required: [user, secret]
      additionalProperties: false
      properties:
        user: {type: string}
        secret: {type: string}

    LoginReply:
      type: object
      required: [token, user, role, expires]
      properties:
        token: {type: string, description: The bearer token.}
        user: {type: string}
        role: {type: string, description: 'From the Policy-Base: e.g. doctor, nurse, patient, manager.'}
        expires: {type: string, format: date-time}

    Me:
      type: object
      required: [user, role, may]
      properties:
        user: {type: string}
        role: {type: string}
        may:
          type: array
          description: |
            What the user may do, in this order: request (the Policy-Base
            offers them a service: GET /api/services lists them), then each
            robot command the access policy allows (schedule, reschedule, start,
            stop, brake, release), see_plan, manage_users. Cancelling is decided
            per request: may_cancel in GET /api/requests.
          items:
            type: string
            enum: [request, schedule, reschedule, start, stop, brake, release, see_plan, manage_users]

    NewItem:
      type: object
      description: An office object; a missing confidential or urgent counts as false.
      additionalProperties: false
      properties:
        category: {type: string}
        confidential: {type: boolean}
        urgent: {type: boolean}

    Item:
      type: object
      description: An office object's three attributes.
      required: [category, confidential, urgent]
      properties:
        category: {type: string, description: '"confidential" when the caller may not see the category.'}
        confidential: {type: boolean, nullable: true}
        urgent: {type: boolean, nullable: true}

    NewRequest:
      type: object
      description: A request of a setting of requests (the hospital, the care home) names from and to, and no item (400); one of a setting of objects (the office) names its item, and no from or to (400).
      required: [service, for]
      additionalProperties: false
      properties:
        service: {type: string, description: 'A service of the setting, e.g. deliverMedicine, or its console word (medicine): GET /api/services lists both. An unknown one is a 422.'}
        for: {type: string, description: Who the service is for (a user id).}
        from: {type: string, description: 'A place name or id (femaleWard, 109).'}
        to: {type: string, description: 'A place name or id.'}
        item: {$ref: '#/components/schemas/NewItem'}

    RequestView:
      type: object
      description: A request as the caller may see it; absent fields have no value.
      required: [id, service, requested_by, requested_for, state]
      properties:
        id: {type: integer, format: int64}
        service: {type: string}
        requested_by: {type: string}
        requested_for: {type: string}
        from: {type: string}
        to: {type: string}
        item: {$ref: '#/components/schemas/Item'}
        state:
          type: string
          enum: [accepted, scheduled, in_service, completed, failed, cancelled]
        reason: {type: string, description: "Why it failed or was cancelled, when known; a fleet's request: in its 201 the fleet policy's sentence about it (\"request 7 went to r1: r2 has no locked drawer; ...\"), later the robot that took it (\"taken by r1 from r2\")."}
        may_cancel:
          type: boolean
          description: |
            In GET /api/requests, for a request still to be served: whether the
            caller may withdraw it, by the Policy-Base's cancellation policy
            (may_cancel/2). Absent elsewhere.
        eta:
          $ref: '#/components/schemas/EtaView'
          description: |
            In GET /api/requests, for a request in the visits ahead: when the
            robot expects to have served it. Absent elsewhere.
        robot:
          type: string
          description: |
            A fleet's: the robot that holds the request (the one that served it,
            once done); absent while it waits for a robot that may take it, and
            on a lone robot's server.

    EtaView:
      type: object
      description: |
        The Memory Manager's estimated time of arrival: when the robot expects
        to have made the request's last visit of the plan. Each leg takes the
        mean of its learned durations; the straight-line distance at the
        robot's top speed only where it never drove that leg.
      required: [request, t, clock, from_experience, source]
      properties:
        request: {type: integer, format: int64}
        t: {type: number, description: Simulated time in seconds.}
        clock: {type: string, description: 'The simulated clock, hh:mm:ss.'}
        from_experience: {type: boolean, description: 'True when every leg up to it has a learned duration.'}
        source: {type: string, description: 'Said to people, e.g. "from experience: 6 legs driven before".'}

    PlanView:
      type: object
      required: [order, summary, visits_ahead]
      properties:
        order:
          type: array
          description: The request ids in the order they are served.
          items: {type: integer, format: int64}
        summary: {type: string}
        visits_ahead:
          type: array
          items: {$ref: '#/components/schemas/VisitView'}
        refusal: {type: string, description: 'Why the Policy-Base refuses the plan; absent when it is valid.'}
        etas:
          type: array
          description: The estimated time of arrival of every request in the visits ahead, in their order.
          items: {$ref: '#/components/schemas/EtaView'}
        robots:
          type: array
          description: |
            A fleet's: each robot's own plan, in the world file's order (then
            order, visits_ahead and etas above are theirs one robot after the
            other, summary and refusal each robot's under its name). Absent on a
            lone robot's server.
          items: {$ref: '#/components/schemas/RobotPlanView'}

    RobotPlanView:
      type: object
      required: [robot, order, summary, visits_ahead, etas]
      properties:
        robot: {type: string}
        order:
          type: array
          items: {type: integer, format: int64}
        summary: {type: string}
        visits_ahead:
          type: array
          items: {$ref: '#/components/schemas/VisitView'}
        refusal: {type: string}
        etas:
          type: array
          items: {$ref: '#/components/schemas/EtaView'}

    VisitView:
      type: object
      required: [place, requests]
      properties:
        place: {type: string}
        requests:
          type: array
          items: {type: integer, format: int64}

    Why:
      type: object
      required: [lines, about]
      properties:
        lines:
          type: array
          items: {type: string}
        about:
          type: array
          description: |
            For each request of the plan in force that the caller may see, in
            the plan's order: the lines about it, as the setting picks them (the
            hospital's steps name their request, the office's lines their
            receiver). A request no line speaks of has an empty list.
          items: {$ref: '#/components/schemas/WhyAbout'}

    WhyAbout:
      type: object
      required: [request, lines]
      properties:
        request: {type: integer, format: int64}
        lines:
          type: array
          items: {type: string}

    RobotView:
      type: object
      required: [state, service_started, x, y, yaw_deg, t, clock, activity]
      properties:
        state:
          type: string
          enum: [IDLE, IN_SERVICE, BRAKED]
        service_started: {type: boolean}
        x: {type: number}
        y: {type: number}
        yaw_deg: {type: number, description: 'The heading in degrees, in (-180, 180].'}
        t: {type: number, description: Simulated time in seconds.}
        clock: {type: string, description: The simulated time as a clock.}
        activity: {type: string, description: "What the robot does, said to people; \"serving another person's request\" when the caller may not see the request served (and serving is then absent)."}
        target: {type: string, description: The place driven to; absent when not driving.}
        serving: {type: integer, format: int64, description: The request served now; absent when none.}
        name: {type: string, description: "The robot's name in the world file (r1, r2, ... in a fleet)."}

    CommandReply:
      type: object
      required: [command, done, message, state]
      properties:
        command:
          type: string
          enum: [schedule, reschedule, start, stop, brake, release]
        done: {type: boolean, description: 'True when the command did what it names; false when nothing was to do (already braked, not braked, not started, not planned).'}
        message: {type: string}
        state:
          type: string
          enum: [IDLE, IN_SERVICE, BRAKED]
          description: "The robot's state; a fleet's, for a command to every robot: BRAKED when every robot is braked, IN_SERVICE when any serves, else IDLE."

    PersonView:
      type: object
      required: [id, description]
      properties:
        id: {type: string}
        description: {type: string}

    PlaceView:
      type: object
      required: [name, id, label, x, y]
      properties:
        name: {type: string}
        id: {type: integer}
        label: {type: string}
        x: {type: number}
        y: {type: number}

    WorldView:
      type: object
      required: [setting, file, bounds, walls, places, start]
      properties:
        setting: {type: string, example: hospital}
        file: {type: string, example: hospital.world}
        bounds:
          type: array
          minItems: 4
          maxItems: 4
          items: {type: number}
        walls:
          type: array
          items: {$ref: '#/components/schemas/WallView'}
        places:
          type: array
          items: {$ref: '#/components/schemas/PlaceView'}
        start: {type: string, description: The name of the place where the robot starts and returns.}

    WallView:
      type: object
      required: [cx, cy, width, height, yaw_deg]
      properties:
        cx: {type: number}
        cy: {type: number}
        width: {type: number}
        height: {type: number}
        yaw_deg: {type: number}

    ServiceView:
      type: object
      required: [service, words]
      properties:
        service: {type: string}
        words: {type: string}
        console_word: {type: string, description: 'The short word people type for the service (console_word/2 of the Task-Procedure Base); a request may name it in place of the service.'}

    FormView:
      type: object
      description: |
        The request form as the setting contract's form/1 lays it out
        (src/main/prolog/README.md, "The setting contract"): the fields in
        the order a console line gives them, the flags that may follow, the
        slots the form fills itself. The web panel and the remote console
        draw their forms from it.
      required: [usage, fields, flags, plain, fixed, requesters]
      properties:
        usage: {type: string, description: 'How a console line is typed, e.g. "request SERVICE FOR FROM TO".'}
        fields:
          type: array
          items:
            type: object
            required: [slot, word, values, choices, help]
            properties:
              slot: {type: string, enum: [service, for, from, to, category], description: 'The request body field it fills (category fills item.category).'}
              word: {type: string, description: 'How a console names it, e.g. SERVICE or RECEIVER.'}
              values:
                type: string
                enum: [services, people, receivers, places, choices]
                description: 'Where its words come from: GET /api/services, GET /api/people (receivers: but the requesters), GET /api/places, or the choices listed.'
              choices: {type: array, items: {type: string}, description: 'The allowed words, for values choices (the office categories); empty otherwise.'}
              help: {type: string, description: 'What it is, in the Policy-Base''s words.'}
        flags:
          type: array
          items:
            type: object
            required: [slot, help]
            properties:
              slot: {type: string, enum: [confidential, urgent], description: 'The item field it sets.'}
              help: {type: string}
        plain:
          type: array
          description: Words that may follow the fields and set nothing (the office's regular); the web panel shows none.
          items:
            type: object
            required: [word, help]
            properties:
              word: {type: string}
              help: {type: string}
        fixed:
          type: object
          additionalProperties: {type: string}
          description: 'Slots the form fills itself, e.g. {"service": "deliverObject"} at the office''s desk.'
        requesters: {type: array, items: {type: string}, description: 'Who enters requests for others at a desk (the office''s secretary).'}

    AuditView:
      type: object
      required: [at, user, action, outcome, rule, detail]
      properties:
        at: {type: string, format: date-time}
        user: {type: string, nullable: true, description: 'null for the server itself (the first manager account).'}
        action: {type: string}
        outcome:
          type: string
          enum: [allowed, refused]
        rule: {type: string, nullable: true}
        detail: {type: string, nullable: true}

    UserView:
      type: object
      required: [user, created, locked]
      properties:
        user: {type: string}
        created: {type: string, format: date-time}
        locked: {type: boolean}

    NewUser:
      type: object
      required: [user, secret]
      additionalProperties: false
      properties:
        user:
          type: string
          pattern: '^[a-z][A-Za-z0-9_]{0,31}$'
        secret:
          type: string
          minLength: 8
          description: At least 8 characters, at most 72 bytes in UTF-8, no control characters, not a common secret.

    SecretBody:
      type: object
      required: [secret]
      additionalProperties: false
      properties:
        user: {type: string, description: Ignored.}
        secret:
          type: string
          minLength: 8
          description: At least 8 characters, at most 72 bytes in UTF-8, no control characters, not a common secret.
        current:
          type: string
          description: The secret set now; needed (and only read) when it is the caller's own account.

    FactBody:
      type: object
      additionalProperties: false
      required: [fact]
      properties:
        fact: {type: string, example: "user(p06,'F. Kay',patient,'Regular Patient',femaleWard)"}
    FactReply:
      type: object
      additionalProperties: false
      required: [kind, key, fact, applies]
      properties:
        kind: {type: string, example: user_facts:user/5}
        key: {type: string}
        fact: {type: string}
        applies: {type: string, example: now}
    UserAdded:
      type: object
      required: [user]
      properties:
        user: {type: string}

    Event:
      type: object
      description: One timeline event, the data of an SSE message.
      required: [t, clock, kind, text]
      properties:
        t: {type: number, description: Simulated time in seconds.}
        clock: {type: string}
        kind: {type: string, description: 'e.g. activated, plan, leg, task, arrived, service_completed, brake.'}
        request: {type: integer, format: int64, description: The request it is about; absent for none.}
        text: {type: string}
