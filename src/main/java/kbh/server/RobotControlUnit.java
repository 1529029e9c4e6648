package kbh.server;

import java.time.Duration;
import java.util.ArrayList;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.List;
import kbh.planner.AccessPolicy;
import kbh.server.auth.Accounts;
import kbh.server.store.Store;
import kbh.server.store.StoreException;
import kbh.service.ExecutivePlan;
import kbh.service.Visit;
import kbh.sim.RobotState;
import kbh.supervisor.Ack;
import kbh.supervisor.CancelResult;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.util.Angles;
import kbh.util.Timeline;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The robot control system unit of the thesis's reference deployment
 * (section 4.3, Fig. 4.3-1): the one Executive Supervisor, running
 * continuously, offered to HRI panels that reach it over the network. Every
 * action is first put to the Policy-Base's access policy for the logged-in
 * user, and written to the audit log with what was decided and by which rule.
 */
public final class RobotControlUnit implements AutoCloseable {
    /** How long a call waits for the supervisor's threads: far above a planning query's limit (2 s). */
    static final Duration ANSWER_TIME = Duration.ofSeconds(30);
    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(RobotControlUnit.class);

    /** The first robot's supervisor: its door and setting speak for the one Policy-Base of every robot. */
    private final ExecutiveSupervisor es;
    /** Every robot this unit drives, in the world file's order: one, or a fleet's. */
    private final List<Robot> robots;
    /** The fleet, its floor desk and planner lane; all null for a lone robot. */
    private final kbh.fleet.Fleet fleet;
    private final kbh.fleet.FloorDesk desk;
    private final kbh.supervisor.PlannerLane lane;
    /** The pool of requests robot processes share (kbh serve --store): null for a data folder of its own. */
    private final kbh.server.store.RequestPool pool;
    private final PoolClaims claims;
    /** The other processes' robots on this process's panels (a shared database's fleet); else null. */
    private final PoolPanels others;
    /** The plan whose explanation was last asked for the other processes' panels, and that explanation. */
    private volatile String explainedFor = "";
    private volatile List<kbh.planner.ExplanationStep> explained = List.of();
    private final PoolFleet poolFleet;
    /** What panels and the journal see: the lone robot's timeline, or the fleet's merged with its robots'. */
    private final Timeline timeline;
    private final WorldModel world;
    private final AccessPolicy access;
    private final Store store;
    private final Accounts accounts;
    private final int run;
    private final Journal journal;
    private final EventHub events;
    private final FailedLoginAudit failedLogins;

    /** A robot of this unit: its name in the world file and its supervisor. */
    private record Robot(String name, ExecutiveSupervisor es) {
    }

    /**
     * A lone robot.
     *
     * @param es a supervisor not yet activated
     * @param run this start's number in the data folder (1 for the first)
     */
    public RobotControlUnit(ExecutiveSupervisor es, WorldModel world, AccessPolicy access, Store store,
            Accounts accounts, int run) {
        this(List.of(new Robot(world.robots().get(0).name(), es)), null, null, es.timeline(), world, access, store,
                accounts, run, null, null);
    }

    /**
     * One robot of a fleet whose processes share a database (kbh serve --store postgresql://... --robot NAME): any
     * process takes a request into the shared pool, and each robot claims what it serves, with a lease.
     *
     * @param es a supervisor not yet activated, of the world's robot of this name
     */
    public RobotControlUnit(ExecutiveSupervisor es, WorldModel world, AccessPolicy access, Store store,
            Accounts accounts, int run, kbh.server.store.RequestPool pool, kbh.planner.FleetPolicy policy) {
        this(List.of(new Robot(world.robots().get(0).name(), es)), null, null, es.timeline(), world, access, store,
                accounts, run, pool, new PoolFleet(pool, policy, es, world));
    }

    /**
     * A fleet: every request goes through the fleet policy to a robot's door; the panels see every robot.
     *
     * @param fleet the fleet, its supervisors not yet activated
     * @param lane the planner lane its supervisors share
     * @param fleetLine the fleet's own timeline, where its decisions are said
     */
    public RobotControlUnit(kbh.fleet.Fleet fleet, kbh.supervisor.PlannerLane lane, Timeline fleetLine,
            WorldModel world, AccessPolicy access, Store store, Accounts accounts, int run) {
        this(fleet.robots().stream().map(m -> new Robot(m.name(), m.supervisor())).toList(), fleet, lane,
                merged(fleet, fleetLine), world, access, store, accounts, run, null, null);
    }

    private RobotControlUnit(List<Robot> robots, kbh.fleet.Fleet fleet, kbh.supervisor.PlannerLane lane,
            Timeline timeline, WorldModel world, AccessPolicy access, Store store, Accounts accounts, int run,
            kbh.server.store.RequestPool pool, PoolFleet poolFleet) {
        this.es = robots.get(0).es();
        this.robots = robots;
        this.fleet = fleet;
        this.lane = lane;
        this.timeline = timeline;
        this.world = world;
        this.access = access;
        this.store = store;
        this.accounts = accounts;
        this.run = run;
        this.journal = new Journal(store, run, timeline, this::simMillis);
        this.pool = pool;
        this.poolFleet = poolFleet;
        for (Robot r : robots) {
            journal.watch(fleet == null && pool == null ? null : r.name(), r.es());
        }
        if (pool != null) {
            journal.pooled(pool);
            this.claims = new PoolClaims(pool, poolFleet, store, robots.get(0).name(), es, journal, run,
                    new PoolClaims.Panel() {
                        @Override
                        public String view() {
                            return writtenView();
                        }

                        @Override
                        public String carryOut(String command, String user) {
                            return carriedOut(command, user);
                        }
                    });
            this.others = new PoolPanels(pool, claims);
        } else {
            this.claims = null;
            this.others = null;
        }
        if (pool != null) {
            this.desk = null; // ids come from the shared database
        } else if (fleet == null) {
            es.numberRequestsFrom(journal.firstNewId());
            this.desk = null;
        } else {
            journal.watch(fleet);
            fleet.numberFrom(journal.firstNewId());
            this.desk = new kbh.fleet.FloorDesk(fleet, e -> timeline.add(simMillis(), kbh.util.EventKind.PLANNER_ERROR,
                    "Fleet: it could not hand on requests (" + kbh.util.Failures.describe(e) + "); each robot keeps"
                    + " what it holds"));
        }
        this.events = new EventHub(timeline, this::mayShow, this::pose, s -> accounts.session(s.token()) != null);
        this.failedLogins = new FailedLoginAudit(store, java.time.Clock.systemUTC());
    }

    /** One timeline of the fleet's decisions and every robot's events, each under its robot's name. */
    private static Timeline merged(kbh.fleet.Fleet fleet, Timeline fleetLine) {
        Timeline all = new Timeline();
        fleetLine.onEvent(e -> all.add(e.simMillis(), e.kind(), e.text(), e.requestId()));
        for (kbh.fleet.Fleet.Member m : fleet.robots()) {
            m.supervisor().timeline().onEvent(e -> all.add(e.simMillis(), e.kind(), m.name() + ": " + e.text(),
                    e.requestId()));
        }
        return all;
    }

    /** @return whether this unit drives a fleet */
    public boolean isFleet() {
        return fleet != null;
    }

    /** @return whether a robot's controller still runs (a fleet goes on while one does) */
    public boolean robotControllerRunning() {
        return robots.stream().anyMatch(r -> r.es().robotControllerRunning());
    }

    /**
     * Starts the robot: the supervisor's threads at once (the API and the brake answer from now on), then, on a
     * thread of its own, the requests left outstanding by the last run, planned again one by one; the service loop
     * starts again if it ran before. A backlog of hundreds takes tens of seconds to plan again (issue 27, row 12):
     * nobody waits for it to brake or to post.
     */
    public void start() {
        robots.forEach(r -> r.es().activate());
        if (claims != null) {
            // The pool is the journal of every robot: nothing to replay; what this robot held before goes back.
            claims.start();
            if (!es.plansRounds() && "true".equals(store.setting("service_started"))) {
                es.startService().join();
            }
            return;
        }
        List<Long> again = journal.outstandingAtStart();
        if (run > 1) {
            timeline.add(simMillis(), kbh.util.EventKind.RESTARTED, "Server restarted (start " + run + " on this data folder):"
                    + (fleet == null ? " the robot starts again from its start point, "
                    + es.setting().startPoint().label() : " each robot starts again from its own start point")
                    + (again.isEmpty() ? "; no request was outstanding"
                            : "; " + again.size() + " outstanding request(s) to plan again: " + ids(again)));
        }
        Thread replay = new Thread(() -> {
            try {
                if (!again.isEmpty()) {
                    journal.replay(again, this::take);
                    robots.forEach(r -> r.es().schedule().join());
                }
                if (!es.plansRounds() && "true".equals(store.setting("service_started"))) {
                    robots.forEach(r -> r.es().startService().join());
                }
            } catch (RuntimeException e) {
                org.slf4j.LoggerFactory.getLogger(RobotControlUnit.class).error("planning the last run's requests"
                        + " again stopped: {}; they stay in the journal for the next start",
                        kbh.util.Failures.describe(e));
            }
        }, "journal-replay");
        replay.setDaemon(true);
        replay.start();
    }

    /** @return how many requests of the last run are still to be planned again (0 once the restart is over) */
    public int replaying() {
        return journal.replaying();
    }

    /** @return the event stream's clients */
    public EventHub events() {
        return events;
    }

    /** @return the accounts and sessions */
    public Accounts accounts() {
        return accounts;
    }

    /** @return the supervisor, for the server's own use (tests, benchmarks); a fleet's first robot's */
    public ExecutiveSupervisor supervisor() {
        return es;
    }

    /**
     * Takes a request: a lone robot's door, or the fleet, which names the robot whose door takes it (on the floor's
     * stepping thread, as the fleet decides everything). Waits for the answer.
     */
    private Ack take(RequestForm form) {
        if (fleet == null) {
            return es.submit(form).join();
        }
        return onFloor(() -> fleet.submit(form), "take the request");
    }

    /** @return the work's answer, done on the fleet's floor; a floor that takes no step is a 503 */
    private <T> T onFloor(java.util.function.Supplier<T> work, String what) {
        try {
            return desk.onFloor(work);
        } catch (StoreException | ApiException e) {
            throw e;
        } catch (kbh.fleet.FloorDesk.NoStep e) {
            throw new ApiException(503, e.getMessage()); // the desk's own sentence: the floor took no step
        } catch (java.util.concurrent.CompletionException e) {
            if (e.getCause() instanceof StoreException se) {
                throw se;
            }
            throw failed(what, e.getCause() == null ? e : e.getCause());
        } catch (RuntimeException e) {
            throw failed(what, e);
        }
    }

    // ---- sessions

    /** @return the session of a bearer token, or 401 */
    public Accounts.Session session(String token) {
        Accounts.Session s = accounts.session(token);
        if (s == null) {
            throw new ApiException(401, token == null ? "log in first: POST /api/login, then send"
                    + " Authorization: Bearer TOKEN" : "the token is unknown or has expired: log in again");
        }
        return s;
    }

    /** Logs a user in, or says why not (401, 403, 429). */
    public Views.LoginReply login(Views.LoginBody body) {
        if (body == null || blank(body.user()) || body.secret() == null) {
            throw new ApiException(400, "a log-in needs {\"user\": ID, \"secret\": SECRET}");
        }
        Accounts.Login l = accounts.login(body.user(), body.secret());
        if (l instanceof Accounts.Refused r) {
            failedLogins.refused(body.user(), r.message());
            throw new ApiException(r.status(), r.message());
        }
        Accounts.Session s = ((Accounts.Accepted) l).session();
        store.audit(s.user(), "login", "allowed", null, "role " + s.role());
        return new Views.LoginReply(s.token(), s.user(), s.role(),
                java.time.Instant.ofEpochMilli(s.expiresAtMillis()).toString());
    }

    /** The robot commands a panel may offer, in the order they are listed in GET /api/me's "may". */
    private static final List<String> COMMANDS = List.of("schedule", "reschedule", "start", "stop", "brake",
            "release");

    /**
     * @return the caller and what they may do: a service to request, each robot command the supervisor's door
     *     lets them give, seeing the plan, managing users (a panel shows only these)
     */
    public Views.MeView me(Accounts.Session s) {
        List<String> may = new ArrayList<>();
        if (!services(s).isEmpty()) {
            may.add("request");
        }
        for (String command : COMMANDS) {
            if (es.door().command(s.user(), command) == null) {
                may.add(command);
            }
        }
        for (String action : List.of("see_plan", "manage_users")) {
            if (access.decide(s.user(), action).allowed()) {
                may.add(action);
            }
        }
        return new Views.MeView(s.user(), s.role(), may);
    }

    /** Ends a session. */
    public void logout(Accounts.Session s) {
        accounts.logout(s.token());
        store.audit(s.user(), "logout", "allowed", null, null);
    }

    // ---- requests

    /** An answer to POST /api/requests: the request, and whether it was made by an earlier post with the same key. */
    public record Submitted(Views.RequestView request, boolean again) {
    }

    /** One lock per user: a user's posts are taken one at a time, so that a key goes with its own request. */
    private final java.util.concurrent.ConcurrentHashMap<String, Object> posting = new java.util.concurrent.ConcurrentHashMap<>();

    /**
     * Takes a request once per Idempotency-Key (issue 27, row 15): a retry with the key of a request already
     * accepted gets that request's 201 again and makes no new one, also after a restart (the key is in the journal,
     * with the request); the same key with another body is a 422. Without a key, every post is a new request.
     *
     * @param key the client's Idempotency-Key header, or null
     */
    public Submitted submit(Accounts.Session s, Views.NewRequest n, String key) {
        Store.Idempotency idem = key == null ? null : new Store.Idempotency(checkedKey(key), fingerprint(n));
        synchronized (posting.computeIfAbsent(s.user(), u -> new Object())) {
            if (idem != null) {
                Store.Keyed earlier = store.byIdempotencyKey(s.user(), idem.key());
                if (earlier != null) {
                    if (!earlier.bodyHash().equals(idem.bodyHash())) {
                        throw new ApiException(422, "the Idempotency-Key '" + idem.key() + "' came with another"
                                + " request (request " + earlier.id() + "); a new request needs a new key");
                    }
                    Store.RequestRow r = store.request(earlier.id());
                    return new Submitted(view(s, withState(r, Journal.ACCEPTED)), true);
                }
                journal.expectKey(s.user(), idem);
            }
            try {
                return new Submitted(submit(s, n), false);
            } finally {
                journal.forgetKey(s.user());
            }
        }
    }

    private static String checkedKey(String key) {
        if (key.isEmpty() || key.length() > 100 || !key.chars().allMatch(c -> c > 0x20 && c < 0x7f)) {
            throw new ApiException(400, "an Idempotency-Key is 1 to 100 visible ASCII characters, such as a UUID");
        }
        return key;
    }

    /** @return the SHA-256 of the body as the server read it: the same fields and values give the same hash */
    private static String fingerprint(Views.NewRequest n) {
        try {
            byte[] json = ApiJson.MAPPER.writeValueAsBytes(n);
            return java.util.HexFormat.of().formatHex(java.security.MessageDigest.getInstance("SHA-256").digest(json));
        } catch (com.fasterxml.jackson.core.JsonProcessingException | java.security.NoSuchAlgorithmException e) {
            throw new IllegalStateException("cannot hash a request body", e);
        }
    }

    /**
     * Takes a request through the Executive Supervisor's one door (the access policy for the logged-in user, then
     * the Policy-Base's intake); this layer only maps the door's answer to a status code: 201, or 400 (a form the
     * setting cannot read), 403 (the access policy), 422 (the Policy-Base's refusal).
     */
    private Views.RequestView submit(Accounts.Session s, Views.NewRequest n) {
        Request.Item item = n.item() == null ? null : new Request.Item(n.item().category(),
                Boolean.TRUE.equals(n.item().confidential()), Boolean.TRUE.equals(n.item().urgent()));
        Ack ack;
        RequestForm form = new RequestForm(0, s.user(), n.service(), n.requestedFor(), n.from(), n.to(), item);
        if (pool != null) {
            return intoThePool(s, form);
        }
        String[] words = new String[1]; // a fleet's: the fleet policy's sentence about it, as the console says it
        try {
            ack = fleet == null ? await(es.submit(form), "take the request") : onFloor(() -> {
                Ack a = fleet.submit(form);
                words[0] = a.accepted() ? fleet.decisions().get(a.requestId()) : null;
                return a;
            }, "take the request");
        } catch (StoreException e) { // the journal could not commit it: the request manager took it back
            throw new ApiException(503, e.sentence() + ", so the request was not taken and nothing was planned; send"
                    + " it again when GET /api/health says the store is ok");
        }
        if (!ack.accepted()) {
            throw refused(s, "request", status(ack), ack.message(), ack.rule());
        }
        // The audit log's line was written with the request, in its transaction (Journal).
        // The 201 says what was done: accepted (it may be scheduled already; GET /api/requests says so).
        return view(s, Journal.row(request(ack.requestId()), Journal.ACCEPTED, words[0],
                journal.holder(ack.requestId())));
    }

    private static int status(Ack ack) {
        return switch (ack.kind()) {
            case MALFORMED -> 400;
            case ACCESS -> 403;
            case UNAVAILABLE -> 503;
            case QUOTA -> 429;
            default -> 422;
        };
    }

    /** A process's posts into the shared pool are weighed one at a time: each sees the one before it. */
    private final Object poolIntake = new Object();

    /**
     * A request into the pool that robot processes share: this robot's door weighs it against every outstanding
     * request of the database (the quota over every robot, the setting's intake), and the database numbers and
     * journals it, unclaimed; whichever robot has room claims it.
     */
    private Views.RequestView intoThePool(Accounts.Session s, RequestForm form) {
        synchronized (poolIntake) {
            List<Request> others = PoolClaims.othersInPool(store, es, 0);
            long mine = others.stream().filter(r -> r.requestedBy().equals(s.user())).count()
                    + es.requests().outstanding().stream().filter(r -> r.requestedBy().equals(s.user())).count();
            kbh.supervisor.Door.Refusal full = es.door().quota(s.user(), mine);
            if (full != null) {
                throw refused(s, "request", 429, full.sentence(), full.rule());
            }
            // Weighed under the id it will likely get (the database's next): the setting's duplicate rule compares ids.
            RequestForm numbered = new RequestForm(store.maxRequestId() + 1, form.requestedBy(), form.service(),
                    form.requestedFor(), form.from(), form.to(), form.item());
            Ack weighed = await(es.checkOnly(numbered, others), "take the request");
            if (!weighed.accepted()) {
                throw refused(s, "request", status(weighed), weighed.message(), weighed.rule());
            }
            kbh.supervisor.Setting setting = es.setting();
            String service = setting.serviceNamed(form.service());
            String named = setting.personId(form.requestedFor());
            String forId = named != null ? named : form.requestedFor();
            Request.Item i = form.item();
            // Numbered by the database, and decided by the fleet policy with that number, under its lock.
            long id = store.insertNewRequest(n -> {
                kbh.planner.FleetPolicy.Decision d = poolFleet.decide(n, service, s.user(), forId, form.from(),
                        form.to());
                return new Store.RequestRow(n, service, s.user(), forId, form.from(), form.to(),
                        i == null ? null : i.category(), i == null ? null : i.confidential(), i == null ? null
                                : i.urgent(), Journal.ACCEPTED, d.words(), d.robot());
            }, run, simMillis(), journal.key(s.user()), new Store.AuditLine(s.user(), "request", "request ?: "
                    + service + " for " + forId), PoolClaims.LEASE_MS);
            return view(s, store.request(id));
        }
    }


    /** @return a request this run took, at the robot that holds it, or waiting for one; null when none has it */
    private Request request(long id) {
        String holder = journal.holder(id);
        for (Robot r : robots) {
            if (holder == null || holder.equals(r.name())) {
                Request found = r.es().requests().get(id);
                if (found != null) {
                    return found;
                }
            }
        }
        return journal.waiting(id);
    }

    /** @return the robot that holds a request, or null (a lone robot's unit has no fleet to ask) */
    private Robot holderOf(long id) {
        String name = journal.holder(id);
        return robots.stream().filter(r -> r.name().equals(name)).findFirst().orElse(null);
    }

    /** @return every request the caller may see, with its state, by id */
    public List<Views.RequestView> requests(Accounts.Session s) {
        java.util.Set<Long> cancellable = new java.util.HashSet<>();
        java.util.Map<Long, kbh.memory.Eta> etas = new java.util.HashMap<>();
        for (Robot robot : robots) {
            cancellable.addAll(await(robot.es().cancellableBy(s.user()), "ask the cancellation policy"));
            etas.putAll(robot.es().etas());
        }
        List<Request> waiting = journal.waitingRequests();
        if (!waiting.isEmpty()) { // the fleet's, held by no robot: the same cancellation policy decides
            cancellable.addAll(await(lane.ask(() -> es.setting().cancellable(s.user(), waiting)),
                    "ask the cancellation policy"));
        }
        List<Views.RequestView> out = new ArrayList<>();
        List<Store.RequestRow> rows = store.requests();
        // Who may see which: one question of the access policy for the whole list.
        List<Boolean> visible = access.maySee(s.user(), rows.stream().map(r -> new String[] {r.requestedBy(),
                r.requestedFor()}).toList());
        for (int i = 0; i < rows.size(); i++) {
            Store.RequestRow r = rows.get(i);
            if (visible.get(i)) {
                String live = pool == null ? journal.state(r.id()) : null; // the pool's rows are every robot's
                Views.RequestView v = view(s, live == null ? r : withState(r, live));
                out.add(OPEN_STATES.contains(v.state()) ? withMayCancel(v, cancellable.contains(v.id()),
                        etas.get(v.id())) : v);
            }
        }
        return out;
    }

    private static final java.util.Set<String> OPEN_STATES = java.util.Set.of(Journal.ACCEPTED, Journal.SCHEDULED,
            Journal.IN_SERVICE);

    private static Views.RequestView withMayCancel(Views.RequestView v, boolean may, kbh.memory.Eta eta) {
        return new Views.RequestView(v.id(), v.service(), v.requestedBy(), v.requestedFor(), v.from(), v.to(),
                v.item(), v.state(), v.reason(), may, eta == null ? null : Views.EtaView.of(v.id(), eta), v.robot());
    }

    /** Withdraws a request, if the Policy-Base's cancellation policy lets the caller. */
    public Views.RequestView cancel(Accounts.Session s, long id) {
        if (pool != null && request(id) == null) {
            Store.RequestRow row = store.request(id);
            if (row == null || !maySee(s.user(), row.requestedBy(), row.requestedFor())) {
                throw new ApiException(404, "there is no request " + id + " that you may see");
            }
            return cancelElsewhere(s, row);
        }
        Request r = request(id);
        if (r == null || !maySee(s.user(), r.requestedBy(), r.requestedFor())) {
            throw new ApiException(404, "there is no request " + id + " that you may see");
        }
        CancelResult c = fleet == null ? await(es.cancel(id, s.user()), "cancel") : onFloor(() -> {
            // On the stepping thread, so that no hand-on moves the request meanwhile.
            if (fleet.waiting().containsKey(id)) {
                return fleet.withdrawWaiting(id, s.user());
            }
            Robot holder = holderOf(id);
            return holder == null ? CancelResult.UNKNOWN : holder.es().cancel(id, s.user()).join();
        }, "cancel");
        switch (c) {
            case CANCELLED -> store.audit(s.user(), "cancel", "allowed", null, "request " + id);
            case NOT_OUTSTANDING -> throw refused(s, "cancel", 409, "request " + id + " is "
                    + journal.state(id) + "; only an outstanding request can be cancelled", null);
            case NOT_ALLOWED -> throw refused(s, "cancel", 403, s.user() + " may not withdraw request " + id + " of "
                    + r.requestedBy() + " (rule may_cancel/2 of the Policy-Base)", "may_cancel/2");
            default -> throw new ApiException(404, "there is no request " + id);
        }
        return view(s, Journal.row(r, journal.state(id), null, journal.holder(id)));
    }

    /**
     * Withdraws a request of a shared database that this process's robot does not hold: one no robot holds is
     * withdrawn in the database, as the cancellation policy here says; one another process's robot holds is withdrawn
     * by that process, asked through the database, as its cancellation policy (the same Policy-Base) says.
     */
    private Views.RequestView cancelElsewhere(Accounts.Session s, Store.RequestRow row) {
        long id = row.id();
        String holder = pool.holder(id);
        String me = robots.get(0).name();
        CancelResult c;
        if (!OPEN_STATES.contains(row.state())) {
            c = CancelResult.NOT_OUTSTANDING;
        } else if (holder == null || !holder.equals(me) && !others.others().contains(holder)) {
            // Nobody serves it (in the pool, or its robot's process is gone): the policy here decides.
            Request r = Journal.request(row);
            boolean may = await(es.mayCancel(s.user(), r), "ask the cancellation policy");
            if (may && !pool.cancelUnheld(id, "cancelled by " + s.user(), run, simMillis())) {
                throw refused(s, "cancel", 409, "request " + id + " was taken by a robot meanwhile; ask again", null);
            }
            c = may ? CancelResult.CANCELLED : CancelResult.NOT_ALLOWED;
        } else {
            String answer = null;
            if (!holder.equals(me)) {
                try {
                    answer = others.ask(holder, "cancel " + id, s.user());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                if (answer == null) {
                    throw new ApiException(503, unanswered(holder, "cancel request " + id));
                }
            }
            if (answer == null || answer.equals(CancelResult.UNKNOWN.name())) { // being handed to its robot
                throw refused(s, "cancel", 409, "request " + id + " is being handed to " + holder + "; ask again in a"
                        + " moment", null);
            }
            c = CancelResult.valueOf(answer);
        }
        switch (c) {
            case CANCELLED -> store.audit(s.user(), "cancel", "allowed", null, "request " + id + " at " + (holder == null
                    ? "the pool" : holder));
            case NOT_OUTSTANDING -> throw refused(s, "cancel", 409, "request " + id + " is " + store.request(id).state()
                    + "; only an outstanding request can be cancelled", null);
            case NOT_ALLOWED -> throw refused(s, "cancel", 403, s.user() + " may not withdraw request " + id + " of "
                    + row.requestedBy() + " (rule may_cancel/2 of the Policy-Base)", "may_cancel/2");
            default -> throw new ApiException(404, "there is no request " + id);
        }
        return view(s, store.request(id));
    }

    /**
     * Received: the caller confirms the hand-over of a request the robot waits at. Whoever may see the request
     * (the access policy's see/2: the people it is by and for, the staff) may confirm it.
     */
    public Views.RequestView received(Accounts.Session s, long id) {
        Request r = request(id);
        if (r == null || !maySee(s.user(), r.requestedBy(), r.requestedFor())) {
            throw new ApiException(404, "there is no request " + id + " that you may see");
        }
        kbh.supervisor.Door.Answer<kbh.supervisor.HandOverResult> answer = fleet == null
                ? es.confirmHandOver(s.user(), id, s.user()) : onFloor(() -> {
                    Robot holder = holderOf(id);
                    return (holder == null ? es : holder.es()).confirmHandOver(s.user(), id, s.user());
                }, "confirm the hand-over");
        kbh.supervisor.HandOverResult done = allowed(s, "received", answer);
        if (done != kbh.supervisor.HandOverResult.CONFIRMED) {
            throw refused(s, "received", 409, "the robot is not waiting at a hand-over of request " + id
                    + (es.confirmsHandOvers() ? "" : " (this server takes hand-overs as done on arrival;"
                    + " kbh serve --handovers confirmed makes it wait)"), null);
        }
        store.audit(s.user(), "received", "allowed", null, "request " + id);
        return view(s, Journal.row(r, journal.state(id), null, journal.holder(id)));
    }

    // ---- the plan and the robot

    /**
     * @return this robot as the other processes of a shared database show it: written with its report, so without
     *     waiting for the planner thread (the explanation of a new plan is asked, and written at a later round)
     */
    private String writtenView() {
        Robot me = robots.get(0);
        Views.RobotPlanView plan = planOf(me);
        String key = plan.order() + "|" + plan.summary() + "|" + plan.refusal();
        if (!key.equals(explainedFor)) {
            explainedFor = key;
            me.es().explanation().thenAccept(steps -> explained = steps);
        }
        return PoolPanels.written(robotView(null, me), poseOf(me), plan, explained);
    }

    /** @return the plan in force, for who may see it */
    public Views.PlanView plan(Accounts.Session s) {
        check(s, "see the plan", access.decide(s.user(), "see_plan"));
        if (fleet == null && others == null) {
            Views.RobotPlanView p = planOf(robots.get(0));
            return new Views.PlanView(p.order(), p.summary(), p.visitsAhead(), p.refusal(), p.etas(), null);
        }
        // A fleet: each robot's plan, and robot by robot the order of all (what each serves first comes first); on a
        // shared database the other processes' robots' as they last wrote them.
        List<Views.RobotPlanView> each = new ArrayList<>(robots.stream().map(this::planOf).toList());
        if (others != null) {
            others.plans().forEach(p -> each.add(p.plan()));
        }
        List<Long> order = each.stream().flatMap(p -> p.order().stream()).toList();
        List<Views.VisitView> ahead = each.stream().flatMap(p -> p.visitsAhead().stream()).toList();
        List<Views.EtaView> etas = each.stream().flatMap(p -> p.etas().stream()).toList();
        String summary = String.join("; ", each.stream().map(p -> p.robot() + ": " + p.summary()).toList());
        List<String> refused = each.stream().filter(p -> p.refusal() != null).map(p -> p.robot() + ": " + p.refusal())
                .toList();
        return new Views.PlanView(order, summary, ahead, refused.isEmpty() ? null : String.join("; ", refused), etas,
                each);
    }

    private Views.RobotPlanView planOf(Robot r) {
        ExecutivePlan p = r.es().currentPlan();
        List<Views.VisitView> ahead = new ArrayList<>();
        for (Visit v : r.es().visitsAhead()) {
            ahead.add(new Views.VisitView(v.place(), v.tasks().stream().map(t -> t.requestId()).distinct().toList()));
        }
        List<Views.EtaView> etas = new ArrayList<>();
        r.es().etas().forEach((id, eta) -> etas.add(Views.EtaView.of(id, eta)));
        return new Views.RobotPlanView(r.name(), p.order(), p.summary(), ahead, p.refusal(), etas);
    }

    /** @return the Policy-Base's explanation of the plan, one line a step, and the lines about each planned request */
    public Views.WhyView why(Accounts.Session s) {
        check(s, "ask why", access.decide(s.user(), "see_plan"));
        // A fleet: the fleet policy's words for each request first, then each robot's plan explained.
        java.util.Map<Long, String> decided = fleet == null ? java.util.Map.of()
                : onFloor(() -> new java.util.TreeMap<>(fleet.decisions()), "explain the fleet's decisions");
        List<String> text = new ArrayList<>();
        java.util.Map<Long, List<String>> linesOf = new java.util.HashMap<>();
        List<Request> planned = new ArrayList<>();
        for (Robot robot : robots) {
            List<kbh.planner.ExplanationStep> steps = await(robot.es().explanation(), "explain the plan");
            java.util.function.LongFunction<List<String>> lines = kbh.planner.ExplanationStep.index(steps);
            String who = fleet == null && others == null ? "" : robot.name() + ": ";
            steps.forEach(step -> text.add(who + step.text()));
            RequestManager.View all = robot.es().requests();
            for (long id : robot.es().currentPlan().order()) {
                Request r = all.get(id);
                if (r != null) {
                    planned.add(r);
                    List<String> about = new ArrayList<>();
                    if (decided.containsKey(id)) {
                        about.add(decided.get(id));
                    }
                    lines.apply(id).forEach(line -> about.add(who + line));
                    linesOf.put(id, about);
                }
            }
        }
        if (others != null) { // the other processes' robots, as each last wrote its plan and why
            for (PoolPanels.Explained e : others.plans()) {
                String who = e.plan().robot() + ": ";
                e.why().forEach(step -> text.add(who + step.text()));
                java.util.function.LongFunction<List<String>> lines = kbh.planner.ExplanationStep.index(e.why());
                for (long id : e.plan().order()) {
                    Store.RequestRow row = store.request(id);
                    if (row != null) {
                        planned.add(Journal.request(row));
                        linesOf.put(id, lines.apply(id).stream().map(line -> who + line).toList());
                    }
                }
            }
        }
        // Who may see which: one question of the access policy for every planned request.
        List<Boolean> visible = access.maySee(s.user(), planned.stream().map(r -> new String[] {r.requestedBy(),
                r.requestedFor()}).toList());
        List<Views.WhyAbout> about = new ArrayList<>();
        for (int i = 0; i < planned.size(); i++) {
            if (visible.get(i)) {
                about.add(new Views.WhyAbout(planned.get(i).id(), linesOf.get(planned.get(i).id())));
            }
        }
        return new Views.WhyView(text, about);
    }

    /**
     * Carries out one of the Executive Supervisor's buttons (schedule, reschedule, start, stop, brake, release)
     * through its one door, as the logged-in user; a refusal of the access policy is a 403.
     */
    public Views.CommandReply command(Accounts.Session s, String command) {
        if (others != null && (command.equals("brake") || command.equals("release"))) {
            return audited(s, command, acrossProcesses(s, command));
        }
        if (fleet == null) {
            return audited(s, command, commandTo(s, command, es));
        }
        // A fleet: every robot, in the world file's order; the door's refusal (the same for each) stops at the first.
        List<String> said = new ArrayList<>();
        boolean done = false;
        if (command.equals("brake")) {
            // STOP: every robot's brake is given before any is waited for, so that no robot waits for another's.
            List<CompletableFuture<kbh.supervisor.Door.Answer<Boolean>>> each = robots.stream()
                    .map(r -> r.es().brake(s.user(), PANEL)).toList();
            for (int i = 0; i < robots.size(); i++) {
                boolean braked = allowed(s, command, await(each.get(i), command));
                said.add(robots.get(i).name() + ": " + (braked ? "braked" : "the robot is already braked"));
                done |= braked;
            }
            return audited(s, command, new Views.CommandReply(command, done, String.join("; ", said), fleetState()));
        }
        for (Robot r : robots) {
            Views.CommandReply one = commandTo(s, command, r.es());
            said.add(r.name() + ": " + one.message());
            done |= one.done();
        }
        return audited(s, command, new Views.CommandReply(command, done, String.join("; ", said), fleetState()));
    }

    /** brake or release one robot of a fleet (a panel's per-robot brake); the fleet hands on what it may. */
    public Views.CommandReply command(Accounts.Session s, String command, String robotName) {
        if (!command.equals("brake") && !command.equals("release")) {
            throw new ApiException(404, "a robot of its own takes brake or release; the fleet's other commands are"
                    + " POST /api/robot/" + kbh.util.Printable.inLine(command));
        }
        List<String> names = new ArrayList<>(robots.stream().map(Robot::name).toList());
        if (others != null) {
            List<String> elsewhere = others.others();
            if (elsewhere.contains(robotName)) {
                return audited(s, command, inAnotherProcess(s, command, robotName));
            }
            names.addAll(elsewhere);
        }
        Robot r = robots.stream().filter(x -> x.name().equals(robotName)).findFirst().orElseThrow(() ->
                new ApiException(404, "there is no robot '" + kbh.util.Printable.inLine(robotName) + "'; the robots"
                        + " are " + String.join(", ", names)));
        Views.CommandReply one = commandTo(s, command, r.es());
        return audited(s, command, new Views.CommandReply(command, one.done(), r.name() + ": " + one.message(),
                one.state()));
    }

    /**
     * STOP (or its release) on a shared database's fleet: this process's robot at once, then every other robot that
     * reported within the lease, through its process, whose answers are awaited together.
     */
    private Views.CommandReply acrossProcesses(Accounts.Session s, String command) {
        Views.CommandReply own = commandTo(s, command, es); // a refusal of the access policy is a 403 here
        List<String> said = new ArrayList<>(List.of(robots.get(0).name() + ": " + own.message()));
        boolean done = own.done();
        try {
            for (java.util.Map.Entry<String, String> a : others.askAll(command, s.user()).entrySet()) {
                said.add(a.getValue() == null ? unanswered(a.getKey(), command) : a.getValue());
                done |= a.getValue() != null && carriedOut(a.getValue());
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            said.add("the other robots' answers were not awaited (the server is stopping)");
        }
        return new Views.CommandReply(command, done, String.join("; ", said), es.state().name());
    }

    /** A brake or release of a robot whose process is another: asked through the database, its answer awaited. */
    private Views.CommandReply inAnotherProcess(Accounts.Session s, String command, String robotName) {
        kbh.supervisor.Door.Refusal no = es.door().command(s.user(), command);
        if (no != null) { // the same Policy-Base would refuse it there: not asked
            throw refused(s, command, 403, no.sentence(), no.rule());
        }
        String answer;
        try {
            answer = others.ask(robotName, command, s.user());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            answer = null;
        }
        return new Views.CommandReply(command, answer != null && carriedOut(answer),
                answer == null ? unanswered(robotName, command) : answer, es.state().name());
    }

    private static String unanswered(String robot, String command) {
        return robot + ": asked to " + command + " through the shared database; its process has not answered within "
                + PoolPanels.ANSWER_WAIT_MS / 1000 + " s" + (command.equals("brake")
                        ? " (it brakes at its next round, if it still runs)" : "; not done, and no longer asked");
    }

    private static boolean carriedOut(String answer) {
        return answer.endsWith(": braked") || answer.endsWith(": released");
    }

    /**
     * Carries out a brake, a release or a cancel that a panel of another process asked of this robot, as that user.
     *
     * @return "r2: braked" and the like; for "cancel ID" the {@link CancelResult}'s name
     */
    private String carriedOut(String command, String user) {
        String name = robots.get(0).name();
        if (command.matches("cancel [0-9]{1,18}")) {
            long id = Long.parseLong(command.substring("cancel ".length()));
            // Not yet in the supervisor (reserved for this robot, being handed over): the asker says to ask again.
            return es.requests().get(id) == null ? CancelResult.UNKNOWN.name() : await(es.cancel(id, user), "cancel")
                    .name();
        }
        if (!command.equals("brake") && !command.equals("release")) {
            return name + ": not done: no command " + command;
        }
        boolean brake = command.equals("brake");
        kbh.supervisor.Door.Answer<Boolean> a = await(brake ? es.brake(user, PANEL) : es.release(user, PANEL), command);
        if (!a.allowed()) {
            return name + ": not done: " + a.refusal().sentence();
        }
        return name + ": " + (brake ? (a.value() ? "braked" : "the robot is already braked")
                : (a.value() ? "released" : "the robot is not braked"));
    }

    /** @return a fleet's state in one word: BRAKED when every robot is, IN_SERVICE when any serves, else IDLE */
    private String fleetState() {
        List<kbh.supervisor.SupervisorState> each = robots.stream().map(r -> r.es().state()).toList();
        if (each.stream().allMatch(x -> x == kbh.supervisor.SupervisorState.BRAKED)) {
            return kbh.supervisor.SupervisorState.BRAKED.name();
        }
        return each.contains(kbh.supervisor.SupervisorState.IN_SERVICE) ? kbh.supervisor.SupervisorState.IN_SERVICE
                .name() : kbh.supervisor.SupervisorState.IDLE.name();
    }

    private Views.CommandReply commandTo(Accounts.Session s, String command, ExecutiveSupervisor es) {
        String u = s.user();
        return switch (command) {
            case "schedule" -> planned(es, command, allowed(s, command, await(es.schedule(u), command)));
            case "reschedule" -> planned(es, command, allowed(s, command, await(es.reschedule(u), command)));
            case "start" -> {
                String why = allowed(s, command, await(es.startService(u), command));
                if (why == null) {
                    store.putSetting("service_started", "true");
                }
                yield reply(es, command, why == null, why == null ? "started" : "not started: " + why);
            }
            case "stop" -> braked(es, command, allowed(s, command, await(es.stopService(u), command)), "stopped");
            case "brake" -> braked(es, command, allowed(s, command, await(es.brake(u, PANEL), command)),
                    "braked");
            case "release" -> {
                boolean done = allowed(s, command, await(es.release(u, PANEL), command));
                yield reply(es, command, done, done ? "released" : "the robot is not braked");
            }
            default -> throw new ApiException(404, "no command " + command);
        };
    }

    /**
     * The command is done (the robot is braked): a full disk that keeps the audit log from recording it must not
     * turn the answer into a failure, so the reply says both.
     */
    private Views.CommandReply audited(Accounts.Session s, String command, Views.CommandReply reply) {
        try {
            store.audit(s.user(), command, "allowed", null, reply.message());
            return reply;
        } catch (StoreException e) {
            return new Views.CommandReply(reply.command(), reply.done(), reply.message() + "; the audit log could"
                    + " not record it: " + e.sentence(), reply.state());
        }
    }

    /** Why the robot braked, on the timeline every panel sees: who asked is the audit log's, for the manager. */
    private static final String PANEL = "asked at an HRI panel";

    /** @return the command's own answer, or a 403 with the door's sentence when the access policy refused it */
    private <T> T allowed(Accounts.Session s, String command, kbh.supervisor.Door.Answer<T> a) {
        if (!a.allowed()) {
            throw refused(s, command, 403, a.refusal().sentence(), a.refusal().rule());
        }
        return a.value();
    }

    private static Views.CommandReply reply(ExecutiveSupervisor es, String command, boolean done, String message) {
        return new Views.CommandReply(command, done, message, es.state().name());
    }

    private static Views.CommandReply planned(ExecutiveSupervisor es, String command, ExecutivePlan p) {
        return reply(es, command, p.valid(), p.valid() ? p.summary() : "not planned: " + p.refusal());
    }

    private static Views.CommandReply braked(ExecutiveSupervisor es, String command, boolean done, String word) {
        return reply(es, command, done, done ? word : "the robot is already braked");
    }

    /**
     * @return the robot's state and pose; what it does and for which request only when the caller may see that
     *     request (a patient's panel does not say that the robot brings another patient's medicine)
     */
    public Views.RobotView robot(Accounts.Session s) {
        return robotView(s, robots.get(0));
    }

    /**
     * @return every robot this unit drives, in the world file's order (one for a lone robot); on a shared database,
     *     this process's robot, then the others as their processes last wrote them
     */
    public List<Views.RobotView> robots(Accounts.Session s) {
        List<Views.RobotView> out = new ArrayList<>(robots.stream().map(r -> robotView(s, r)).toList());
        if (others != null) {
            out.addAll(others.views(id -> {
                Store.RequestRow row = store.request(id);
                return row != null && maySee(s.user(), row.requestedBy(), row.requestedFor());
            }));
        }
        return out;
    }

    /** @param s the caller, whose view hides a request it may not see; null for everything (other processes') */
    private Views.RobotView robotView(Accounts.Session s, Robot robot) {
        ExecutiveSupervisor es = robot.es();
        RobotState r = es.robot();
        Place target = es.currentTarget();
        Long serving = es.servingRequest();
        Request served = serving == null ? null : es.requests().get(serving);
        // No session: the view other processes read, which hide what their caller may not see.
        boolean shown = s == null || served == null || maySee(s.user(), served.requestedBy(), served.requestedFor());
        return new Views.RobotView(es.state().name(), es.serviceStarted(), round(r.x()), round(r.y()),
                round(Angles.degrees(r.yaw())), round(r.time()), Timeline.clock(Math.round(r.time() * 1000)),
                shown ? es.activity() : "serving another person's request",
                target == null ? null : target.name(), serving == null || !shown ? null : serving, robot.name());
    }

    /** @return the people the caller may see (a patient: only themselves) */
    public List<Views.PersonView> people(Accounts.Session s) {
        List<Views.PersonView> out = new ArrayList<>();
        es.setting().people().forEach((id, d) -> {
            if (id.equals(s.user()) || maySee(s.user(), id, id)) {
                out.add(new Views.PersonView(id, d));
            }
        });
        return out;
    }

    /** @return the floor plan for a map: the world's bounds, walls, places and the robot's start */
    public Views.WorldView world() {
        double[] b = world.bounds();
        List<Views.WallView> walls = world.walls().stream().map(w -> new Views.WallView(round(w.cx()), round(w.cy()),
                round(w.width()), round(w.height()), round(Math.toDegrees(w.yaw())))).toList();
        return new Views.WorldView(es.setting().name(), world.source().getFileName().toString(),
                List.of(round(b[0]), round(b[1]), round(b[2]), round(b[3])), walls, places(),
                es.setting().startPoint().name());
    }

    /** @return the robot's pose, the route it follows, its target and the people walking: one "pose" event */
    private java.util.Map<String, Object> pose() {
        java.util.Map<String, Object> m = poseOf(robots.get(0));
        m.put("people", es.people().stream().map(p -> List.of(round(p.x()), round(p.y())))
                .toList()); // positions only: a map names nobody
        // Every robot, the first too, under its name: a fleet's map draws each (the fields above are the first's).
        List<java.util.Map<String, Object>> each = new ArrayList<>(robots.stream().map(RobotControlUnit::poseOf).toList());
        if (others != null) {
            each.addAll(others.poses()); // the other processes' robots, as each last wrote itself
        }
        m.put("robots", each);
        return m;
    }

    private static java.util.Map<String, Object> poseOf(Robot robot) {
        ExecutiveSupervisor es = robot.es();
        RobotState r = es.robot();
        Place target = es.currentTarget();
        java.util.Map<String, Object> m = new java.util.LinkedHashMap<>();
        m.put("name", robot.name());
        m.put("t", round(r.time()));
        m.put("x", round(r.x()));
        m.put("y", round(r.y()));
        m.put("yaw_deg", round(Angles.degrees(r.yaw()))); // the simulator's yaw grows as the robot turns
        m.put("state", es.state().name());
        m.put("service_started", es.serviceStarted()); // with the state, what a panel's badge says in words
        m.put("target", target == null ? null : target.name());
        m.put("route", es.route().stream().map(p -> List.of(round(p.x()), round(p.y()))).toList());
        return m;
    }

    /** @return the places of the world */
    public List<Views.PlaceView> places() {
        return world.places().stream().map(p -> new Views.PlaceView(p.name(), p.id(), p.label(), p.x(), p.y()))
                .toList();
    }

    /** @return the services the caller may request for themselves or others, from the Policy-Base */
    public List<Views.ServiceView> services(Accounts.Session s) {
        List<Views.ServiceView> out = new ArrayList<>();
        for (String service : es.door().offered(s.user(), es.setting().services())) {
            out.add(new Views.ServiceView(service, es.setting().serviceWords(service),
                    es.setting().consoleWord(service)));
        }
        return out;
    }

    /** @return the request form, as the setting contract lays it out, with who enters requests for others */
    public Views.FormView form() {
        kbh.planner.FormLayout f = es.setting().form();
        return new Views.FormView(f.usage(), f.fields(), f.flags(), f.plain(), f.fixed(), es.setting().requesters());
    }

    /** @return the last lines of the audit log, for who manages users */
    public List<Views.AuditView> audit(Accounts.Session s, int last) {
        check(s, "read the audit log", access.decide(s.user(), "manage_users"));
        return store.audit(last).stream().map(a -> new Views.AuditView(a.at(), a.user(), a.action(), a.outcome(),
                a.rule(), a.detail())).toList();
    }

    /** Changes the Policy-Base's facts between two planning calls, and waits until it is done. */
    public void changeKnowledge(Runnable change, String what) {
        await(es.changeKnowledge(change), what);
        // A fleet's robots share the one Policy-Base: each of the others' settings reads the new knowledge too.
        for (Robot r : robots.subList(1, robots.size())) {
            await(r.es().changeKnowledge(() -> { }), what);
        }
    }

    /** @throws ApiException 403 unless the caller manages users */
    public void checkManager(Accounts.Session s, String what) {
        check(s, what, access.decide(s.user(), "manage_users"));
    }

    /** @return null while the data folder takes writes; else why not, in a sentence (GET /api/health) */
    public String storeProblem() {
        return store.writeFailure();
    }

    /** Records an action on the audit log. */
    public void audit(String user, String action, String outcome, String detail) {
        store.audit(user, action, outcome, null, detail);
    }

    @Override
    public void close() {
        events.close();
        if (claims != null) {
            claims.close(); // no more claims; what it holds goes back to the pool once the robot has stopped
        }
        if (fleet != null) {
            fleet.end(); // robots that stop from now on are shutting down: nothing is handed on
        }
        robots.forEach(r -> r.es().shutdown());
        if (claims != null) {
            claims.release(); // the robot has stopped: the others may serve what it held unfinished now
        }
        if (lane != null) {
            lane.shutdown();
        }
        journal.close();
    }

    /**
     * Waits for the supervisor's thread that owns the work; a thread that does not answer in time (stuck or
     * dead) gets a 503 instead of a client waiting for ever.
     */
    private static <T> T await(CompletableFuture<T> f, String what) {
        try {
            return f.get(ANSWER_TIME.toMillis(), TimeUnit.MILLISECONDS);
        } catch (TimeoutException e) {
            throw new ApiException(503, "the Executive Supervisor did not " + what + " within "
                    + ANSWER_TIME.toSeconds() + " s; nothing was changed by this call, the robot is as it was");
        } catch (ExecutionException e) {
            Throwable c = e.getCause() == null ? e : e.getCause();
            if (c instanceof StoreException || c instanceof ApiException) {
                throw (RuntimeException) c;
            }
            throw failed(what, c);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new ApiException(503, "interrupted while the Executive Supervisor worked");
        }
    }

    /** A library's words (a NullPointerException's) are the log's, not the person's. */
    private static ApiException failed(String what, Throwable c) {
        LOG.error("the Executive Supervisor could not {}: {}", what, kbh.util.Failures.describe(c));
        return new ApiException(503, "the Executive Supervisor could not " + what + " (" + c.getClass()
                .getSimpleName() + "); nothing was changed by this call; the server's log has the details");
    }

    // ---- access

    private void check(Accounts.Session s, String what, AccessPolicy.Decision d) {
        if (!d.allowed()) {
            throw refused(s, what, 403, s.user() + " may not " + what + ": " + d.sentence(), d.rule());
        }
    }

    private ApiException refused(Accounts.Session s, String what, int status, String message, String rule) {
        store.audit(s.user(), what, "refused", rule, message);
        return new ApiException(status, message, rule);
    }

    private boolean maySee(String user, String by, String forWhom) {
        return access.decide(user, "see", by, forWhom).allowed();
    }

    /** An event goes to a panel whose user may see the request it names, or, naming none, its kind. */
    private boolean mayShow(Accounts.Session s, Timeline.Event e) {
        if (e.requestId() == 0) {
            return access.decide(s.user(), "see_event", e.kind().word()).allowed();
        }
        Request r = request(e.requestId());
        if (r == null || !maySee(s.user(), r.requestedBy(), r.requestedFor())) {
            return false;
        }
        return r.item() == null || !r.item().confidential()
                || access.decide(s.user(), "see_category", r.requestedBy(), r.requestedFor()).allowed();
    }

    private Views.RequestView view(Accounts.Session s, Store.RequestRow r) {
        Views.Item item = null;
        if (r.itemCategory() != null) {
            boolean hidden = Boolean.TRUE.equals(r.itemConfidential())
                    && !access.decide(s.user(), "see_category", r.requestedBy(), r.requestedFor()).allowed();
            item = new Views.Item(hidden ? "confidential" : r.itemCategory(), r.itemConfidential(), r.itemUrgent());
        }
        return new Views.RequestView(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to(), item,
                r.state(), r.reason(), null, null, pool != null ? r.robot() : fleet == null ? null : holderOr(r));
    }

    /** @return the robot that holds the request this run, else the one the journal names (null: it waits) */
    private String holderOr(Store.RequestRow r) {
        String now = journal.holder(r.id());
        return now != null || journal.waiting(r.id()) != null ? now : r.robot();
    }

    private static Store.RequestRow withState(Store.RequestRow r, String state) {
        return new Store.RequestRow(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to(),
                r.itemCategory(), r.itemConfidential(), r.itemUrgent(), state, r.reason(), r.robot());
    }

    private long simMillis() {
        return Math.round(es.robot().time() * 1000);
    }

    private static String ids(List<Long> ids) {
        return String.join(", ", ids.stream().map(String::valueOf).toList());
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }

    static boolean blank(String s) {
        return s == null || s.isBlank();
    }

}
