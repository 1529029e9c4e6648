package kbh.supervisor;

import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.Map;
import kbh.controller.Controller;
import kbh.memory.Eta;
import kbh.memory.EtaEstimator;
import kbh.memory.MemoryManager;
import kbh.world.WorldModel;
import kbh.service.ExecutivePlan;
import kbh.service.Service;
import kbh.service.Visit;
import kbh.sim.RobotState;
import kbh.util.Timeline;
import kbh.world.Place;

/**
 * The Executive Supervisor, the kernel of the robot (section 4.1, Fig.
 * 5.3.3-2), one for every setting: it accepts people's requests, consults the
 * KB Planner through its {@link Setting}, hands the plan to the Service
 * Coordinator and commands the Controller, with the thesis's four threads
 * (HRI panel, planner, robot controller, emergency brake) and its three
 * states (IDLE, IN_SERVICE, BRAKED).
 *
 * <p>Any thread may call the public methods; each one posts its work to the
 * thread that owns it and returns a future, or reads an immutable snapshot.
 */
public final class ExecutiveSupervisor implements EmergencyBrake {
    /** How the timeline says that a plan the Policy-Base refuses keeps the robot where it is. */
    public static final String REFUSED_BEFORE_MOVING = "Request refused before the robot moves: ";

    private final Setting setting;
    private final SupervisorCore core;
    private final RequestManager requests = new RequestManager();
    private final Planning planning;
    private final ServiceLoop loop;
    private final MemoryManager memory;
    private final boolean ownsMemory;

    /**
     * A supervisor with an empty memory of its own (a headless run without --memory).
     *
     * @param setting the plug-in that answers from its Policy-Base (hospital, office, ...)
     * @param controller the robot's Controller on its simulated world
     * @param timeline where events are recorded
     */
    public ExecutiveSupervisor(Setting setting, Controller controller, Timeline timeline) {
        this(setting, controller, timeline, MemoryManager.empty(), true, null);
    }

    /**
     * @param memory the Memory Manager the experiences go to and recall comes from (the caller closes it)
     */
    public ExecutiveSupervisor(Setting setting, Controller controller, Timeline timeline, MemoryManager memory) {
        this(setting, controller, timeline, memory, false, null);
    }

    /**
     * One robot of a fleet: its planner calls go to the fleet's planner lane, one at a time with the other
     * robots' and the fleet's own.
     */
    public ExecutiveSupervisor(Setting setting, Controller controller, Timeline timeline, MemoryManager memory,
            PlannerLane lane) {
        this(setting, controller, timeline, memory, false, lane);
    }

    private ExecutiveSupervisor(Setting setting, Controller controller, Timeline timeline, MemoryManager memory,
            boolean ownsMemory, PlannerLane lane) {
        this.setting = setting;
        this.memory = memory;
        this.ownsMemory = ownsMemory;
        this.core = new SupervisorCore(controller, timeline, lane);
        this.planning = new Planning(core, setting, requests, memory);
        this.loop = new ServiceLoop(core, setting, planning);
        planning.onAbortLeg(loop::abortIfNobodyLeft);
        planning.onInterruptLeg(loop::interruptDriving);
        planning.onVisitUnderWay(loop::visitUnderWay);
        core.onBrake(why -> memory.recorder().braked(why, core.simMillis()));
        // The request lifecycle's two middle steps, from the events that say them: a plan shown or set off
        // schedules its requests, and work for a request (its service started, a leg, a task, an arrival) puts it
        // in service. Every transition then goes to the request manager's listeners, typed.
        timeline.onEvent(e -> {
            if (e.kind() == kbh.util.EventKind.PLAN || e.kind() == kbh.util.EventKind.START) {
                requests.scheduled(planning.inForce().order());
            } else if (e.requestId() != 0 && e.kind().work()) {
                requests.inService(e.requestId());
            }
        });
    }

    /** @return the Memory Manager */
    public MemoryManager memory() {
        return memory;
    }

    /**
     * The estimated time of arrival of every request the robot still serves, in the order of the visits ahead:
     * each leg takes its learned duration, the straight-line estimate when the robot never drove it.
     */
    public Map<Long, Eta> etas() {
        EtaEstimator eta = etaEstimator();
        List<EtaEstimator.Stop> stops = new java.util.ArrayList<>();
        for (Visit v : visitsAhead()) {
            stops.add(new EtaEstimator.Stop(v.place(), v.tasks().stream().map(t -> t.requestId()).distinct().toList()));
        }
        return eta.estimate(loop.position(), stops);
    }

    /**
     * A place the robot will be at and when (a fleet's rule weighs robots by it).
     *
     * @param place a place of the world, or null when the robot has stood at none yet
     * @param seconds from now
     */
    public record WorkStart(String place, double seconds) {
    }

    /**
     * @return where the robot's next piece of work can begin and when: the end of the leg under way (a leg is
     *     driven to its end before a new order starts) with its estimated arrival, or where it stands, now
     */
    public WorkStart workStart() {
        EtaEstimator.Position at = loop.position();
        Place target = currentTarget();
        if (at.legStartMs() < 0 || target == null) {
            return new WorkStart(at.from(), 0);
        }
        Map<Long, Eta> end = etaEstimator().estimate(at, List.of(new EtaEstimator.Stop(target.name(), List.of(-1L))));
        return new WorkStart(target.name(), Math.max(0, end.get(-1L).simMs() - core.simMillis()) / 1000.0);
    }

    /** @return how long legs take for this robot: learned from its memory, else the straight line at top speed */
    public EtaEstimator etaEstimator() {
        WorldModel world = core.controller().sim().model();
        return new EtaEstimator(memory.stm(), name -> world.findPlace(name).orElse(null), kbh.sim.SimWorld.MAX_SPEED);
    }

    /**
     * Numbers the requests accepted from now on from this id up (a server whose journal gave ids before it
     * restarted); call it before {@link #activate()}.
     */
    public void numberRequestsFrom(long first) {
        requests.numberFrom(first);
    }

    /**
     * Whether the robot waits at each hand-over (what the Policy-Base's handover_wait/3 names) until someone
     * confirms it ({@link #confirmHandOver}), as long as the Policy-Base gives, before it drives on; off by default,
     * when a hand-over is taken as done on arrival. Call it before {@link #activate()}.
     */
    public void confirmHandOvers(boolean confirm) {
        loop.confirmHandOvers(confirm);
    }

    /** @return whether the robot waits at hand-overs for a confirmation */
    public boolean confirmsHandOvers() {
        return loop.confirmsHandOvers();
    }

    /**
     * Received: someone confirms that the hand-over of a request took place (the receiver took the medicine, the
     * nurse gave it, the patient joined the robot); the robot drives on.
     *
     * @param by who confirmed, for the timeline ("n01", "the scenario")
     * @return CONFIRMED, or NOT_AWAITED when the robot is not waiting at a hand-over of this request now
     */
    public HandOverResult confirmHandOver(long requestId, String by) {
        return loop.confirm(requestId, by);
    }

    /**
     * Received, through the one door: the acting user confirms a hand-over of a request they may see (the access
     * policy's see/2: whom it is by and for, and the staff).
     *
     * @param by who confirms, as the timeline says it
     */
    public Door.Answer<HandOverResult> confirmHandOver(String actingUser, long requestId, String by) {
        Request r = requests.get(requestId);
        Door.Refusal no = r == null ? null : planning.door().see(actingUser, r);
        return no != null ? new Door.Answer<>(null, no) : new Door.Answer<>(loop.confirm(requestId, by), null);
    }

    /** IDLE to IN_SERVICE: starts the four threads. */
    public void activate() {
        if (planning.replanning().startsAtActivation()) {
            core.startService(); // the robot waits at its start for a round
        }
        core.activate(loop, "Executive Supervisor in service" + planning.replanning().activation(setting)
                + "; simulator initialized");
    }

    /** @return the setting this supervisor serves */
    public Setting setting() {
        return setting;
    }

    /** @return the current state */
    public SupervisorState state() {
        return core.state();
    }

    /** @return the event timeline */
    public Timeline timeline() {
        return core.timeline();
    }

    /** @return every request and its state, as they are now: a snapshot, not the supervisor's own manager */
    public RequestManager.View requests() {
        return requests.view();
    }

    /**
     * Calls the listener each time a request is accepted, refused or changes state (on the thread that changes it,
     * under the request manager's lock): a journal that writes it down. A listener that throws on an acceptance or
     * a cancel undoes it: the exception goes to whoever asked, and the request is as it was.
     */
    public void onRequestChange(java.util.function.Consumer<RequestManager.Entry> listener) {
        requests.onChange(listener);
    }

    /** Request Service: a person's request goes to the HRI panel thread, then to the planner at once. */
    public CompletableFuture<Ack> submit(RequestForm form) {
        return submit(form, List.of());
    }

    /**
     * A fleet's request for this robot: the setting's intake checks it against this robot's outstanding requests
     * and the fleet's others, so that what a lone robot refuses (the same request twice) the fleet refuses too.
     *
     * @param fleetOutstanding the other robots' outstanding requests and those that wait for a robot
     */
    public CompletableFuture<Ack> submit(RequestForm form, List<Request> fleetOutstanding) {
        return core.onHriThread(() -> planning.submit(form, fleetOutstanding), Ack.refused(Ack.Kind.UNAVAILABLE,
                "the Executive Supervisor shut down before the request was taken", null, null));
    }

    /**
     * The door's answer to a fleet's request that no robot may take now, without taking it: the refusal this door
     * would give, or accepted (nothing is recorded or planned), so that a request that waits was weighed as one that
     * a robot takes.
     */
    public CompletableFuture<Ack> checkOnly(RequestForm form, List<Request> fleetOutstanding) {
        return core.onHriThread(() -> planning.checkOnly(form, fleetOutstanding), Ack.refused(Ack.Kind.UNAVAILABLE,
                "the Executive Supervisor shut down before the request was weighed", null, null));
    }

    /** @return the one door every front-end's request and robot command passes, with the acting user */
    public Door door() {
        return planning.door();
    }

    /** Schedule Service by a user, if the access policy lets them (the door). */
    public CompletableFuture<Door.Answer<ExecutivePlan>> schedule(String user) {
        return through(user, "schedule", this::schedule);
    }

    /** Reschedule Service by a user, if the access policy lets them (the door). */
    public CompletableFuture<Door.Answer<ExecutivePlan>> reschedule(String user) {
        return through(user, "reschedule", this::reschedule);
    }

    /** Start Service by a user, if the access policy lets them (the door); the answer's value is why not started. */
    public CompletableFuture<Door.Answer<String>> startService(String user) {
        return through(user, "start", this::startService);
    }

    /** Stop Service by a user (the robot halts where it is until released), if the access policy lets them. */
    public CompletableFuture<Door.Answer<Boolean>> stopService(String user) {
        return through(user, "stop", () -> brake("Stop Service by " + (Door.OPERATOR.equals(user) ? "the operator"
                : user)));
    }

    /**
     * The brake, by a user: the one command the door does not put to the Policy-Base. Asking it would queue the
     * brake behind planning on the one Prolog thread (up to a query's time limit), and safety comes first: the
     * access policy's anyone_may_brake lets every known user brake, and only a logged-in user reaches it over
     * HTTP. The answer's value is whether it braked.
     */
    public CompletableFuture<Door.Answer<Boolean>> brake(String user, String reason) {
        return brake(reason).thenApply(done -> new Door.Answer<>(done, null));
    }

    /** Releases the brake for a user, if the access policy lets them (the door). */
    public CompletableFuture<Door.Answer<Boolean>> release(String user, String reason) {
        return through(user, "release", () -> release(reason));
    }

    /** A robot command through the door: the access policy first, the command only when it allows. */
    private <T> CompletableFuture<Door.Answer<T>> through(String user, String command,
            java.util.function.Supplier<CompletableFuture<T>> action) {
        Door.Refusal no = planning.door().command(user, command);
        if (no != null) {
            return CompletableFuture.completedFuture(new Door.Answer<>(null, no));
        }
        return action.get().thenApply(v -> new Door.Answer<>(v, null));
    }

    /** Schedule Service: plans the requests that wait and records the plan on the timeline. */
    public CompletableFuture<ExecutivePlan> schedule() {
        return planning.schedule(false);
    }

    /** Reschedule Service: plans the outstanding requests again and records the plan. */
    public CompletableFuture<ExecutivePlan> reschedule() {
        return planning.schedule(true);
    }

    /**
     * Start Service: the robot begins the service loop; where the setting plans rounds, the requests that
     * wait go out on one.
     *
     * @return completes with null when started, or with why nothing started
     */
    public CompletableFuture<String> startService() {
        return planning.replanning().start(planning, core);
    }

    /** @return true while the robot controller thread steps the world; false once it ended (shut down, or died) */
    public boolean robotControllerRunning() {
        return core.controllerRunning();
    }

    /** @return true once the robot runs its service loop (in a setting of rounds: from activation) */
    public boolean serviceStarted() {
        return core.serviceStarted();
    }

    /** @return true when the setting plans rounds (the office) */
    public boolean plansRounds() {
        return planning.replanning().rounds();
    }

    /** @return true from the start of a round until the robot is back at its start point (the office) */
    public boolean roundUnderWay() {
        return planning.roundAway();
    }

    /** @return the requests out on the round under way (none where the setting does not plan rounds) */
    public List<Long> roundRequests() {
        return planning.roundRequests().join();
    }

    /** Stop Service / brake: halts the robot at once; completes true when it moved to BRAKED. */
    @Override
    public CompletableFuture<Boolean> brake(String reason) {
        return core.brake(reason);
    }

    /** Releases the brake; completes true when it moved back to IN_SERVICE. */
    @Override
    public CompletableFuture<Boolean> release(String reason) {
        return core.release(reason);
    }

    /**
     * A user withdraws a request, if the Policy-Base's cancellation policy lets them: it leaves the plan
     * wherever it stands (waiting, out on a round, or being served); the leg under way stops when it serves
     * nobody else.
     */
    public CompletableFuture<CancelResult> cancel(long requestId, String userId) {
        return planning.cancel(requestId, userId, true);
    }

    /**
     * Changes the Policy-Base's facts on the planner thread, between two planning calls, then has the setting
     * read its people again; the next plan uses the new knowledge.
     *
     * @param change what is done to the knowledge (a KB Planner call)
     */
    public CompletableFuture<Void> changeKnowledge(Runnable change) {
        return planning.changeKnowledge(change);
    }

    /** @return the outstanding requests this user may withdraw (the Policy-Base's cancellation policy) */
    public CompletableFuture<java.util.Set<Long>> cancellableBy(String userId) {
        return planning.cancellableBy(userId);
    }

    /**
     * @return whether the user may withdraw a request this robot does not hold (one of a fleet's, held by no robot
     *     or by another robot's process), by the same cancellation policy
     */
    public CompletableFuture<Boolean> mayCancel(String userId, Request other) {
        return planning.mayCancel(userId, other);
    }

    /** The operator at the Executive Supervisor's front-end withdraws a request; no user policy applies. */
    public CompletableFuture<CancelResult> cancelAsOperator(long requestId, String why) {
        return planning.cancel(requestId, why, false);
    }

    /** @return the Policy-Base's explanation of the plan in force, one line per step (runs on the planner thread) */
    public CompletableFuture<List<String>> explain() {
        return planning.explain().thenApply(steps -> steps.stream().map(kbh.planner.ExplanationStep::text).toList());
    }

    /** @return the Policy-Base's explanation of the plan in force, step by step, each naming its request if one */
    public CompletableFuture<List<kbh.planner.ExplanationStep>> explanation() {
        return planning.explain();
    }

    /** @return the plan of the requests that wait (the hospital: of every outstanding request) */
    public ExecutivePlan currentPlan() {
        return planning.inForce();
    }

    /** @return the visits the robot still makes, in order: what it is driving through now */
    public List<Visit> visitsAhead() {
        return VisitsAhead.of(loop.visitUnderWay(), planning.executing());
    }

    /** @return the visit the robot is making now (driving there, or doing its tasks), or null */
    public Visit visitUnderWay() {
        return loop.visitUnderWay();
    }

    /** Calls the given listener on the controller thread each time the robot waits at its start with nothing to do. */
    public void onIdleAtStart(Runnable listener) {
        core.onIdleAtStart(listener);
    }

    /**
     * Stops the simulation at the current step. Meant for the robot controller thread (a step observer, the
     * idle listener), so that a headless run ends at an exact simulated time; call {@link #shutdown()} afterwards.
     */
    public void haltSimulation() {
        core.haltSimulation();
    }

    /** @return a snapshot of the robot's pose */
    public RobotState robot() {
        return core.controller().sim().robotState();
    }

    /** @return what the robot is doing now, said to people */
    public String activity() {
        return loop.activity();
    }

    /** @return the behaviour that holds the drive base now, or null when the robot stands */
    public String baseHolder() {
        return core.baseHolder();
    }

    /** @return the place the robot is driving to now, or null when it is not driving */
    public Place currentTarget() {
        return loop.target();
    }

    /** @return the path the robot still follows, as it is now (a copy) */
    public List<kbh.world.Point2> route() {
        return List.copyOf(core.controller().route());
    }

    /** @return where the people of the world are now (a copy) */
    public List<kbh.sim.PersonState> people() {
        return List.copyOf(core.controller().sim().people());
    }

    /** @return the world the robot runs in (immutable) */
    public kbh.world.WorldModel world() {
        return core.controller().sim().model();
    }

    /** @return the Controller's occupancy grid (read-only), for a panel that plans a path of its own */
    public kbh.controller.OccupancyGrid grid() {
        return core.controller().planner().grid();
    }

    /** @return the request whose service is being carried out, or null */
    public Long servingRequest() {
        Service s = loop.coordinator().current();
        return s == null ? null : s.requestId();
    }

    /** @return who took the robot from this request's unfinished service, or null */
    public String interruptedBy(long requestId) {
        return loop.coordinator().interruptedBy(requestId);
    }

    /** @return how far an accepted request's service has got, or null */
    public ServiceProgress progress(long requestId) {
        Service s = planning.service(requestId);
        return s == null ? null : new ServiceProgress(requestId, s.tasksDone(), s.tasks().size());
    }

    /** @return "nurse A. Mim" for a user id, or the id */
    public String describeUser(String id) {
        return setting.describeUser(id);
    }

    /** A fault (a fleet's scripted one, a robot's hardware): the robot halts and brakes until released. */
    public void fault(String why) {
        core.fault(why);
    }

    /** Shuts down through BRAKED to IDLE and stops the threads; outstanding requests stay on record. */
    public void shutdown() {
        if (core.state() != SupervisorState.IDLE) {
            planning.callOffRound().exceptionally(e -> null).join();
        }
        core.shutdown();
        memory.recorder().shiftEnded(core.simMillis());
        if (ownsMemory) {
            memory.close();
        }
    }

    long simMillis() {
        return core.simMillis();
    }
}
