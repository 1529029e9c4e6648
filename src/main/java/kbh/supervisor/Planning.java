package kbh.supervisor;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.service.ExecutivePlan;
import kbh.service.Service;
import kbh.service.ServiceCoordinator;
import kbh.service.TaskOutcome;
import kbh.service.TaskRef;
import kbh.service.TaskResult;
import kbh.service.Visit;

/**
 * What the planner thread owns: the plan in force, the round under way, the
 * services' progress, and every question to the setting's Policy-Base. Other
 * threads post work here and read the published snapshots ({@link #inForce()},
 * the head of the plan being carried out), so the Service Coordinator
 * never sees a half-made plan and the KB Planner is entered from one thread.
 * Requests taken in and withdrawn are {@link RequestDesk}'s part, arrivals
 * {@link Arrivals}'; both work on this state, on the planner thread.
 */
final class Planning implements ServiceCoordinator.Plans {
    static final String GENERATED = "Service plan generated: ";
    static final String RESCHEDULED = "Service rescheduled: ";
    static final String REFUSED_BEFORE_MOVING = ExecutiveSupervisor.REFUSED_BEFORE_MOVING;
    /** The plan last shown on the timeline (planner thread): a round that sets off on another one shows it. */
    private String lastShown;

    private final SupervisorCore core;
    private final Setting setting;
    /** How the robot re-plans: at task boundaries or in rounds, chosen once from the setting. */
    private final Replanning replanning;
    /** The one door every front-end's request passes: the access policy, asked with the acting user. */
    private final Door door;
    private final RequestManager requests;
    /** The Memory Manager: experiences are reported to it, and it is asked before each planning call. */
    private final kbh.memory.MemoryManager memory;
    private final Map<Long, Service> services = new ConcurrentHashMap<>();
    /** The plan of the requests not out on a round (the hospital: every outstanding request). */
    private volatile ExecutivePlan inForce = ExecutivePlan.EMPTY;
    /** What the robot works through: the round's remaining visits, or the visits of the plan in force. */
    private volatile List<Visit> executing = List.of();
    /** Whether a round is away from the start point (published with the visits). */
    private volatile boolean roundAway;
    /** Planner thread only: the round under way, where the setting plans rounds. */
    private final Round round = new Round();
    private volatile java.util.function.BooleanSupplier abortLeg = () -> false;
    /**
     * The cancellation procedures still to be driven, oldest first: written on the planner thread when a request
     * ends early, taken by the robot controller thread before its next visit.
     */
    private final java.util.Queue<BreakOff> breakOffs = new java.util.concurrent.ConcurrentLinkedQueue<>();

    /** One step of a request's cancellation procedure, for the robot controller thread. */
    record BreakOff(long requestId, Setting.BreakOffStep step) {
    }

    private final RequestDesk desk = new RequestDesk(this);
    private final Arrivals arrivals = new Arrivals(this);

    Planning(SupervisorCore core, Setting setting, RequestManager requests, kbh.memory.MemoryManager memory) {
        this.core = core;
        this.setting = setting;
        this.replanning = Replanning.of(setting);
        this.door = new Door(setting.accessPolicy());
        this.requests = requests;
        this.memory = memory;
    }

    // ---- what the planner thread's two helpers (the request desk, the arrivals) read and set

    SupervisorCore core() {
        return core;
    }

    Setting setting() {
        return setting;
    }

    Replanning replanning() {
        return replanning;
    }

    Door door() {
        return door;
    }

    RequestManager requests() {
        return requests;
    }

    kbh.memory.MemoryManager memory() {
        return memory;
    }

    /** @return the Java service objects of the accepted requests, by request id */
    Map<Long, Service> services() {
        return services;
    }

    /** @return the round under way, where the setting plans rounds (planner thread) */
    Round round() {
        return round;
    }

    /** Makes a plan the one in force (planner thread). */
    void putInForce(ExecutivePlan plan) {
        inForce = plan;
    }

    /** @return the plan last shown on the timeline (planner thread) */
    String lastShown() {
        return lastShown;
    }

    /** Notes the plan just shown on the timeline (planner thread). */
    void shown(String summary) {
        lastShown = summary;
    }

    /** Stops the leg under way when nobody it serves is outstanding any more (planner thread). */
    boolean abortLegIfNobodyLeft() {
        return abortLeg.getAsBoolean();
    }

    /**
     * Plans requests through the setting, after the Memory Manager has given the Policy-Base what it learned
     * (Fig. 4.2-3, steps 6-9); planner thread.
     */
    ExecutivePlan plan(List<Request> which) {
        memory.beforePlanning();
        return setting.plan(which, services::get);
    }

    /** Sets what stops the leg under way when a cancel takes out the last request it serves. */
    void onAbortLeg(java.util.function.BooleanSupplier abort) {
        this.abortLeg = abort;
    }

    /** What stops the leg under way when it serves these requests, saying by whom (true when it did). */
    private volatile java.util.function.BiPredicate<java.util.Set<Long>, String> interruptLeg = (serving, by) -> false;

    /** Sets what stops the leg under way for a request that preempts it. */
    void onInterruptLeg(java.util.function.BiPredicate<java.util.Set<Long>, String> interrupt) {
        this.interruptLeg = interrupt;
    }

    /**
     * A request just accepted heads the plan in force while the robot drives a leg for another one: when the
     * Policy-Base lets it preempt that leg (preempts_leg/3), the leg stops and the robot turns to the new first
     * visit; the timeline says so, naming whom the leg was for (planner thread).
     *
     * @return true when the robot turns
     */
    boolean preemptLegFor(long id) {
        Visit v = visitUnderWay.get();
        if (v == null || v.tasks().isEmpty() || inForce.order().isEmpty() || inForce.order().get(0) != id
                || v.tasks().stream().anyMatch(t -> t.requestId() == id)) {
            return false;
        }
        Request current = requests.get(v.tasks().get(0).requestId());
        java.util.Set<Long> serving = new java.util.HashSet<>();
        v.tasks().forEach(t -> serving.add(t.requestId()));
        if (current == null || !setting.preemptsLeg(requests.get(id), current, requests.outstanding())
                || !interruptLeg.test(serving, "request " + id)) {
            return false;
        }
        core.timeline().add(core.simMillis(), kbh.util.EventKind.PREEMPTED, "Leg to " + v.place() + " for request " + current.id()
                + " stopped: request " + id + " preempts it (the leg policy and preempts/2); the robot turns", id);
        memory.recorder().replanned("request " + id + " preempted the leg to " + v.place(), core.simMillis());
        return true;
    }

    /** The visit the robot is driving to now (a snapshot the robot controller thread publishes), or null. */
    private volatile java.util.function.Supplier<Visit> visitUnderWay = () -> null;

    /** Sets where the robot's leg under way is read from. */
    void onVisitUnderWay(java.util.function.Supplier<Visit> visit) {
        this.visitUnderWay = visit;
    }

    /**
     * @return the plan's summary, and when the robot is on a leg for another request than the plan's first, that
     *     it drives that leg to its end first (the robot re-plans at task boundaries, "complete next
     *     localization", section 5.3.4): what is printed is what it does
     */
    String summaryFromHere() {
        Visit v = visitUnderWay.get();
        String summary = inForce.summary();
        if (v == null || v.tasks().isEmpty() || inForce.order().isEmpty()
                || v.tasks().stream().anyMatch(t -> t.requestId() == inForce.order().get(0))) {
            return summary;
        }
        List<String> ids = v.tasks().stream().map(t -> "request " + t.requestId()).distinct().toList();
        return summary + "; first the leg under way, to " + v.place() + " for " + String.join(" and ", ids)
                + ", is driven to its end";
    }

    ExecutivePlan inForce() {
        return inForce;
    }

    /** @return the visits the robot still has to make, in order */
    List<Visit> executing() {
        return executing;
    }

    /** @return the requests out on the round under way (none in the hospital) */
    CompletableFuture<List<Long>> roundRequests() {
        return core.onPlannerThread(() -> List.copyOf(round.requests()));
    }

    CompletableFuture<Void> changeKnowledge(Runnable change) {
        return core.onPlannerThread(() -> {
            change.run();
            setting.knowledgeChanged();
            explained = null; // the Policy-Base's knowledge changed: the next why asks it again
            return null;
        });
    }

    /** @return the outstanding requests the user may withdraw, by the setting's cancellation policy */
    CompletableFuture<java.util.Set<Long>> cancellableBy(String user) {
        return core.onPlannerThread(() -> {
            // One write of the outstanding requests and one question, not one of each per request.
            return new java.util.TreeSet<>(setting.cancellable(user, requests.outstanding()));
        });
    }

    CompletableFuture<Boolean> mayCancel(String user, Request other) {
        return core.onPlannerThread(() -> setting.cancellable(user, List.of(other)).contains(other.id()));
    }

    CompletableFuture<Ack> submit(RequestForm form, List<Request> fleetOutstanding) {
        return core.onPlannerThread(() -> desk.accept(form, fleetOutstanding));
    }

    CompletableFuture<Ack> checkOnly(RequestForm form, List<Request> fleetOutstanding) {
        return core.onPlannerThread(() -> desk.checkOnly(form, fleetOutstanding));
    }

    /**
     * Schedule or Reschedule Service: plans what waits and shows the plan on the timeline, on the planner thread,
     * so the line stands in order with the planner's other events.
     */
    CompletableFuture<ExecutivePlan> schedule(boolean again) {
        return core.onPlannerThread(() -> {
            replanNow(again ? "reschedule" : "schedule");
            show(inForce, again ? RESCHEDULED : GENERATED);
            return inForce;
        });
    }

    /**
     * At Start Service where the robot re-plans at task boundaries: the plan it sets off with, said once more when
     * it is not the one last shown (requests came or went since schedule), so that what is printed is what is
     * done and {@code why} can name the change (planner thread, in order with the planner's other lines).
     */
    CompletableFuture<Void> showBeforeStart() {
        return core.onPlannerThread(() -> {
            if (lastShown != null && inForce.valid() && !inForce.order().isEmpty()
                    && !inForce.summary().equals(lastShown)) {
                show(inForce, RESCHEDULED);
            }
            return null;
        });
    }

    void show(ExecutivePlan p, String prefix) {
        if (p.valid()) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.PLAN, prefix + p.summary());
        } else {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.REFUSED, REFUSED_BEFORE_MOVING + p.refusal());
        }
        lastShown = p.summary();
    }

    CompletableFuture<List<kbh.planner.ExplanationStep>> explain() {
        return core.onPlannerThread(() -> {
            memory.beforePlanning();
            Explained asked = new Explained(inForce, requests.outstanding().stream().map(Request::id).toList(),
                    List.copyOf(round.requests()), memory.stm().version(), null);
            if (explained != null && explained.sameQuestion(asked)) {
                return explained.steps(); // the same plan of the same requests, with the same memory: the same answer
            }
            List<kbh.planner.ExplanationStep> lines = new ArrayList<>();
            if (round.requests().isEmpty()) {
                lines.addAll(setting.explain(requests.outstanding()));
            } else {
                int waiting = waiting().size();
                if (waiting > 0) {
                    // Two plans stand: say which one this is.
                    lines.add(kbh.planner.ExplanationStep.line("The round under way (" + waiting + " request(s) wait"
                            + " for the next round; schedule plans them):"));
                }
                lines.addAll(setting.explain(roundList()));
            }
            List<kbh.planner.ExplanationStep> steps = List.copyOf(lines);
            explained = new Explained(asked.plan(), asked.outstanding(), asked.round(), asked.memory(), steps);
            return steps;
        });
    }

    /**
     * The last explanation given and what it was of (planner thread): a panel asks why every few seconds, and the
     * Policy-Base's answer is the same while the plan in force, the requests, the round and the memory are.
     */
    private record Explained(ExecutivePlan plan, List<Long> outstanding, List<Long> round, int memory,
            List<kbh.planner.ExplanationStep> steps) {
        boolean sameQuestion(Explained other) {
            return plan == other.plan && outstanding.equals(other.outstanding) && round.equals(other.round)
                    && memory == other.memory;
        }
    }

    private Explained explained;

    CompletableFuture<CancelResult> cancel(long id, String by, boolean checkPolicy) {
        return core.onPlannerThread(() -> desk.cancel(id, by, checkPolicy));
    }

    /**
     * Start of a round (the office): the waiting requests, planned, go out together.
     *
     * @return null when the round started, else why not
     */
    CompletableFuture<String> startRound() {
        return core.onPlannerThread(this::startRoundNow);
    }

    /** @return true while a round is away from the start point (a snapshot; any thread) */
    boolean roundAway() {
        return roundAway;
    }

    /**
     * Ends a round that is away with nothing left to do while the robot stands at its start (every request was
     * withdrawn before it set off). Decided on the planner thread, so a round just started is not ended.
     */
    CompletableFuture<Void> endRoundIfNothingLeft() {
        return core.onPlannerThread(() -> {
            if (round.isAway() && executing.isEmpty()) {
                round.end();
                publish();
            }
            return (Void) null;
        }).exceptionally(e -> null);
    }

    /** @return answered once the planner thread has done what was posted before (a cancel's re-planning, say) */
    CompletableFuture<Void> settle() {
        return core.onPlannerThread(() -> (Void) null).exceptionally(e -> null);
    }

    /** Called when the robot is back at its start: the round is over. @return {done, re-scheduled} */
    CompletableFuture<int[]> roundEnded() {
        return core.onPlannerThread(() -> {
            int[] counts = round.end();
            publish();
            return counts;
        });
    }

    /** At shut-down: what was out on a round waits for the next one, and its record says so. */
    CompletableFuture<Void> callOffRound() {
        return core.onPlannerThread(() -> {
            round.callOff(requests, "the round was called off");
            return null;
        });
    }

    /**
     * A request ended before its service was done (cancelled, or failed): the setting's cancellation procedure
     * says what the robot does with what it carries for it: steps the robot drives before its next visit (the
     * timeline says so then, after the lines of the request's end), or that it rides back with the round
     * (planner thread).
     *
     * @return true when what is on board for it rides back to the start with the round
     */
    boolean breakOff(long requestId) {
        Service s = services.get(requestId);
        Request r = requests.get(requestId);
        if (s == null || r == null || s.notStarted() || s.isFinished()) {
            return false; // nothing was taken on board for it, or everything was handed over
        }
        Setting.Cancellation c = setting.cancellationProcedure(s, r);
        for (Setting.BreakOffStep step : c.steps()) {
            breakOffs.add(new BreakOff(requestId, step));
        }
        return c.withTheRound();
    }

    /** @return the next step of a cancellation procedure to drive, or null (robot controller thread) */
    BreakOff nextBreakOff() {
        return breakOffs.poll();
    }

    /**
     * @return how long the robot waits at this visit for each request's hand-over to be confirmed (simulated
     *     seconds, by request id, in the visit's order); only the tasks still to do, only those the Policy-Base
     *     calls hand-overs
     */
    CompletableFuture<java.util.Map<Long, Double>> handOverWaits(Visit visit) {
        return core.onPlannerThread(() -> {
            java.util.Map<Long, Double> out = new java.util.LinkedHashMap<>();
            for (TaskRef t : visit.tasks()) {
                if (toDo(t)) {
                    double w = setting.handOverWait(t, services.get(t.requestId()), requests.get(t.requestId()));
                    if (w > 0) {
                        out.put(t.requestId(), w);
                    }
                }
            }
            return out;
        });
    }

    /**
     * @return no hand-over waits, after the planner failed to say them: a KB Planner that failed brakes the robot
     *     (the tasks stay undone: after a release the robot makes the visit again); one that shut down first does not
     *     (robot controller thread)
     */
    java.util.Map<Long, Double> noHandOverWaits(Throwable failed) {
        Throwable e = failed instanceof java.util.concurrent.CompletionException ? failed.getCause() : failed;
        if (e instanceof PlannerTimeoutException || e instanceof PolicyException) {
            core.fault("the KB Planner failed on a hand-over: " + e.getMessage() + " (release the brake to go on)");
        }
        return java.util.Map.of();
    }

    /** @return true while the request is to be served (any thread: the request records are thread-safe) */
    @Override
    public boolean isOutstanding(long requestId) {
        return requests.isOutstanding(requestId);
    }

    // ---- the Service Coordinator's questions (robot controller thread)

    @Override
    public Visit nextVisit() {
        List<Visit> e = executing;
        return e.isEmpty() ? null : e.get(0);
    }

    @Override
    public Service service(long requestId) {
        return services.get(requestId);
    }

    @Override
    public CompletableFuture<List<TaskResult>> arrived(Visit visit, TaskOutcome how) {
        // The planner shut down first: the visit's tasks stay undone and on record.
        return core.onPlannerThread(() -> arrivals.arrive(visit, how)).exceptionally(e -> List.of());
    }

    @Override
    public String describeUser(String userId) {
        return setting.describeUser(userId);
    }

    @Override
    public boolean reportsEachService() {
        return setting.words().eachService();
    }

    // ---- planner thread

    /** @return null, or why the KB Planner failed (the last good plan then stays) */
    String replanNow(String why) {
        String failed = null;
        memory.recorder().replanned(why, core.simMillis());
        try {
            inForce = plan(waiting());
        } catch (PlannerTimeoutException | PolicyException e) {
            failed = e.getMessage();
            core.timeline().add(core.simMillis(), kbh.util.EventKind.PLANNER_ERROR, "Re-planning (" + why
                    + ") failed, the last good plan stays: " + failed);
        }
        publish();
        return failed;
    }

    /**
     * Publishes what the robot works through: the visits of the round or of the plan in force, less the tasks
     * of requests that ended and the tasks already done (a plan kept after a failed re-planning is stale).
     */
    void publish() {
        List<Visit> out = new ArrayList<>();
        for (Visit v : replanning.worked(this)) {
            List<TaskRef> left = v.tasks().stream().filter(this::toDo).toList();
            if (!left.isEmpty()) {
                out.add(left.size() == v.tasks().size() ? v : new Visit(v.place(), left, v.again()));
            }
        }
        executing = List.copyOf(out);
        roundAway = round.isAway();
    }

    boolean toDo(TaskRef t) {
        Service s = services.get(t.requestId());
        return requests.isOutstanding(t.requestId()) && s != null && t.task() >= s.tasksDone();
    }

    List<Request> waiting() {
        List<Request> out = new ArrayList<>();
        for (Request r : requests.outstanding()) {
            if (!round.requests().contains(r.id())) {
                out.add(r);
            }
        }
        return out;
    }

    List<Request> roundList() {
        List<Request> out = new ArrayList<>();
        for (long id : round.requests()) {
            out.add(requests.get(id));
        }
        return out;
    }

    private String startRoundNow() {
        if (round.isAway()) {
            return "the robot is out on a round; the office robot plans at its start point";
        }
        String failed = replanNow("start");
        if (failed != null) {
            return "the KB Planner failed: " + failed;
        }
        if (inForce.order().isEmpty() && inForce.valid()) {
            return "nothing waits to be served";
        }
        if (!inForce.valid()) {
            show(inForce, GENERATED);
            return inForce.refusal();
        }
        if (!inForce.summary().equals(lastShown)) {
            show(inForce, GENERATED); // the requests changed since the last schedule: the route driven is shown
        }
        round.begin(inForce.order(), inForce.visits());
        core.timeline().add(core.simMillis(), kbh.util.EventKind.START, "Start Service: the robot sets off with "
                + round.requests().size() + " request(s)");
        // The tasks at the start point (taking the objects) are done where the robot stands.
        List<String> done = new ArrayList<>();
        for (long id : round.requests()) {
            Service s = services.get(id);
            while (!s.isFinished() && s.tasks().get(s.tasksDone()).place().equals(setting.startPoint().name())) {
                done.add(s.tasks().get(s.tasksDone()).purpose());
                s.taskDone();
            }
        }
        if (!done.isEmpty()) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.TASK, "At " + setting.startPoint().name() + ": "
                    + String.join("; ", done));
        }
        replanNow("start"); // what waits now is what was entered after the round was planned: nothing, so far
        return null;
    }

}
