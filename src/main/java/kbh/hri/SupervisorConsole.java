package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import kbh.service.ExecutivePlan;
import kbh.service.Visit;
import kbh.supervisor.Ack;
import kbh.supervisor.CancelResult;
import kbh.supervisor.Door;
import kbh.supervisor.EmergencyBrake;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.supervisor.ServiceProgress;
import kbh.supervisor.SupervisorState;
import kbh.world.WorldModel;

/**
 * The HRI Panel of sections 5.2.4 and 5.3.4 over the one Executive Supervisor
 * API, the same in every setting: login, request, schedule, start, cancel,
 * why, status, wait; the robot runs while people type. How a request is
 * typed is the setting's form (the setting contract's form/1), and every
 * check of a request is the door's.
 */
public final class SupervisorConsole extends Console {
    private final ExecutiveSupervisor es;
    /** The setting's form, read once. */
    private final RequestLine line;
    /** How often a wait looks again. */
    private static final long POLL_MS = 5;

    private final ProgressLine progress;
    private final PlanChanges changes = new PlanChanges();
    /** Set by the robot controller thread each step it waits at its start; cleared when it sets off. */
    private volatile boolean idleAtStart = true;

    /** @param es a supervisor not yet activated */
    public SupervisorConsole(ConsoleIo io, ExecutiveSupervisor es) {
        super(io, es.world());
        this.es = es;
        this.line = RequestLine.of(es, () -> user);
        this.progress = new ProgressLine(es.grid());
        es.timeline().onEvent(e -> {
            if (e.kind() == kbh.util.EventKind.LEG || e.kind() == kbh.util.EventKind.START) {
                idleAtStart = false;
            }
            progress.eventAt(e.kind(), es.robot());
            changes.event(e, es.currentPlan().order());
            printEvent(e);
        });
        es.onIdleAtStart(() -> idleAtStart = true);
    }

    @Override
    protected Map<String, String> people() {
        return es.setting().people();
    }

    @Override
    protected String banner() {
        return "Welcome to Knowledge-Based Human-Centered Robot (KBH) services at " + es.setting().title() + " ("
                + world.source().getFileName() + ").";
    }

    @Override
    protected RequestLine requestLine() {
        return line;
    }

    @Override
    protected void request(List<String> a) {
        RequestLine.Read read = line.read(a, user);
        if (read.error() != null) {
            io.println(read.error());
            return;
        }
        submit(read.filled().form(user));
    }

    /** Hands a filled-in form to the supervisor and says what became of it. */
    private void submit(RequestForm form) {
        Ack ack = es.submit(form).join();
        if (ack.accepted()) {
            // Said as the supervisor took it (the door may have read "mail" as the catalogue's Mail).
            io.println("request " + ack.requestId() + " accepted: " + RequestLine.accepted(es.requests().get(ack.requestId()))
                    + RequestLine.next(es.plansRounds(), es.serviceStarted()));
        } else if (ack.requestId() == 0) {
            io.println("request refused: " + ack.message()); // the timeline says the others
        }
    }

    @Override
    protected void schedule() {
        if (es.requests().outstanding().isEmpty()) {
            io.println("nothing to schedule: no outstanding requests (say " + requestUsage() + ")");
            return;
        }
        Door.Answer<ExecutivePlan> a = es.schedule(actingUser()).join();
        if (refused(a)) {
            return;
        }
        ExecutivePlan p = a.value();
        if (!p.valid()) {
            io.println("the requests stay waiting: cancel ID takes one out (status lists them)");
        }
    }

    @Override
    protected void reschedule() {
        if (es.requests().outstanding().isEmpty()) {
            io.println("nothing to reschedule: no outstanding requests");
            return;
        }
        refused(es.reschedule(actingUser()).join());
    }

    /** @return true when the door refused a command; the refusal is said, as every front-end says it */
    private boolean refused(Door.Answer<?> a) {
        if (!a.allowed()) {
            io.println(a.refusal().sentence());
        }
        return !a.allowed();
    }

    @Override
    protected void brake(String reason) {
        Door.Answer<Boolean> a = es.brake(actingUser(), reason).join();
        if (!refused(a) && !a.value()) {
            io.println("the robot is already braked: say release to let it go on");
        }
    }

    @Override
    protected void stop() {
        Door.Answer<Boolean> a = es.stopService(actingUser()).join();
        if (!refused(a) && !a.value()) {
            io.println("the robot is already braked: say release to let it go on");
        }
    }

    @Override
    protected void release() {
        Door.Answer<Boolean> a = es.release(actingUser(), "asked by " + who()).join();
        if (!refused(a) && !a.value()) {
            io.println("the robot is not braked");
        }
    }

    @Override
    protected void start() {
        if (!es.plansRounds() && es.serviceStarted()) {
            Door.Refusal no = es.door().command(actingUser(), "start"); // the door answers first, as on every front-end
            if (no != null) {
                io.println(no.sentence());
                return;
            }
            io.println("the robot is already in service" + (es.state() == SupervisorState.BRAKED
                    ? " but braked: say release" : ""));
            return;
        }
        Door.Answer<String> a = es.startService(actingUser()).join();
        if (refused(a)) {
            return;
        }
        String why = a.value();
        String refusal = es.currentPlan().refusal();
        if (why != null && refusal != null && why.contains(refusal)) {
            // The timeline has just said the Policy-Base's refusal: say it once.
            io.println("not started: the plan is refused (above); the requests stay waiting: cancel ID takes one out"
                    + " (status lists them)");
        } else if (why != null) {
            io.println("not started: " + why);
        } else if (es.requests().outstanding().isEmpty()) {
            io.println("started; the robot waits at its start point for requests");
        }
    }

    @Override
    protected EmergencyBrake emergencyBrake() {
        return es;
    }

    @Override
    protected void cancel(long id) {
        CancelResult r = es.cancel(id, who()).join();
        switch (r) {
            case CANCELLED -> { } // the timeline says it
            case UNKNOWN -> io.println("there is no request " + id + "; status lists them");
            case NOT_OUTSTANDING -> io.println("request " + id + " is not outstanding (" + statusOf(id)
                    + "); nothing to cancel");
            case NOT_ALLOWED -> io.println(who() + " may not withdraw request " + id + " of "
                    + es.describeUser(es.requests().get(id).requestedBy()) + " (the Policy-Base's cancellation policy)");
            default -> throw new IllegalStateException("unknown cancel result " + r);
        }
    }

    @Override
    protected void received(long id) {
        Door.Answer<kbh.supervisor.HandOverResult> a = es.confirmHandOver(actingUser(), id, who());
        if (refused(a)) {
            return;
        }
        if (a.value() == kbh.supervisor.HandOverResult.NOT_AWAITED) {
            io.println("the robot is not waiting at a hand-over of request " + id + (es.confirmsHandOvers() ? ""
                    : " (it takes hand-overs as done on arrival; kbh console --handovers confirmed makes it wait)"));
        } // else the timeline says it
    }

    @Override
    protected void why(Long id) {
        List<kbh.planner.ExplanationStep> steps = es.explanation().join();
        List<String> policy = steps.stream().map(kbh.planner.ExplanationStep::text).toList();
        List<Visit> ahead = es.visitsAhead();
        if (id != null) {
            whyRequest(id, steps, ahead);
            return;
        }
        if (policy.isEmpty() && ahead.isEmpty()) {
            io.println("nothing is planned: no outstanding requests");
            return;
        }
        RunOrder.of(ahead, es.visitUnderWay(), planOrder()).lines().forEach(l -> io.println("  " + l));
        if (changes.last() != null) {
            io.println("  " + changes.last());
        }
        policy.forEach(l -> io.println("  " + l));
        etaLines().forEach(io::println);
    }

    /** why N: where the request stands, its place in the order as it runs, the policy's lines about it. */
    private void whyRequest(long id, List<kbh.planner.ExplanationStep> steps, List<Visit> ahead) {
        RequestManager.Entry e = es.requests().all().stream().filter(x -> x.request().id() == id).findFirst()
                .orElse(null);
        if (e == null) {
            io.println("there is no request " + id + "; status lists them");
            return;
        }
        io.println("  " + es.setting().words().report(withProgress(e, es.servingRequest(),
                es.plansRounds() ? es.roundRequests() : List.of())));
        if (!e.status().outstanding()) {
            return; // done, failed, refused or cancelled: the line above says why, the plan no longer holds it
        }
        String place = RunOrder.of(ahead, es.visitUnderWay(), planOrder()).placeOf(id);
        if (place != null) {
            io.println("  " + place);
        }
        List<String> about = policyLinesAbout(e.request(), steps);
        about.forEach(l -> io.println("  " + l));
        if (about.isEmpty() && place == null) {
            io.println("  request " + id + " waits: the plan in force does not hold it yet (say schedule)");
        }
        etaLines().stream().filter(l -> l.startsWith("  ETA of request " + id + ":")).forEach(io::println);
    }

    /** @return the order of the plan the visits ahead follow: in a setting of rounds the plan in force is the next round's */
    private List<Long> planOrder() {
        return es.plansRounds() ? List.of() : es.currentPlan().order();
    }

    /**
     * @return the steps of the Policy-Base's explanation about this request, as the setting picks them (the web
     *     panel shows the same lines beside each step of the plan)
     */
    private List<String> policyLinesAbout(Request r, List<kbh.planner.ExplanationStep> steps) {
        return es.setting().whyAbout(r, steps);
    }

    /** @return one line per request the robot still serves: when it is expected done, and where the estimate comes from */
    private List<String> etaLines() {
        List<String> out = new ArrayList<>();
        es.etas().forEach((id, eta) -> out.add("  ETA of request " + id + ": " + kbh.util.Timeline.clock(eta.simMs())
                + " (" + eta.source() + ")"));
        return out;
    }

    @Override
    protected List<String> statusLines() {
        List<String> out = new ArrayList<>();
        out.add("[" + clock() + "] state " + es.state() + (es.serviceStarted() ? "" : " (service not started)")
                + "; robot " + whereIs(es.robot()) + (user == null ? "" : "; logged in: " + user));
        out.add("  doing: " + progress());
        List<Visit> ahead = es.visitsAhead();
        List<Long> round = es.plansRounds() ? es.roundRequests() : List.of();
        if (!ahead.isEmpty()) {
            RunOrder.of(ahead, es.visitUnderWay(), planOrder()).lines().forEach(l -> out.add("  " + l));
            out.add("  visits ahead: " + visits(ahead));
            out.addAll(etaLines());
        }
        boolean waitingForRound = es.requests().outstanding().stream().anyMatch(q -> !round.contains(q.id()));
        if (es.plansRounds() ? waitingForRound : !es.requests().outstanding().isEmpty()) {
            out.add("  plan in force" + (es.plansRounds() ? " for the next round" : " (the Policy-Base's order)")
                    + ": " + es.currentPlan().summary());
        }
        Long serving = es.servingRequest();
        for (RequestManager.Entry e : es.requests().all()) {
            out.add("  " + es.setting().words().report(withProgress(e, serving, round)));
        }
        return out;
    }

    /** @return the entry, its reason saying where an outstanding request stands now */
    private RequestManager.Entry withProgress(RequestManager.Entry e, Long serving, List<Long> round) {
        long id = e.request().id();
        ServiceProgress s = es.progress(id);
        if (!e.status().outstanding() || s == null) {
            return e;
        }
        String note = null;
        if (serving != null && serving == id) {
            note = "being served, " + s.tasksDone() + " of " + s.tasks() + " tasks done";
        } else if (es.interruptedBy(id) != null) {
            note = s.tasksDone() + " of " + s.tasks() + " tasks done; interrupted by " + es.interruptedBy(id)
                    + ", it resumes later";
        } else if (round.contains(id)) {
            note = "on the round under way";
        }
        return note == null ? e : new RequestManager.Entry(e.request(), e.status(),
                e.reason() == null ? note : e.reason() + "; " + note);
    }


    private String visits(List<Visit> ahead) {
        List<String> parts = new ArrayList<>();
        for (Visit v : ahead) {
            String place = world.findPlace(v.place()).map(p -> p.label()).orElse(v.place());
            List<String> ids = v.tasks().stream().map(t -> String.valueOf(t.requestId())).distinct().toList();
            parts.add(place + (v.again() ? " again" : "") + " (request " + String.join(", ", ids) + ")");
        }
        return String.join(", ", parts);
    }

    @Override
    protected String progress() {
        Visit v = es.visitUnderWay();
        String p = progress.describe(es.currentTarget(), es.robot(), es.activity());
        if (v != null && es.currentTarget() != null) {
            p += " (" + RunOrder.requests(v) + ")";
        }
        return es.state() == SupervisorState.BRAKED ? "BRAKED (say release): " + p : p;
    }

    @Override
    protected String leaveQuestion() {
        List<Request> left = es.requests().outstanding();
        if (left.isEmpty()) {
            return null;
        }
        return (left.size() == 1 ? "1 request is" : left.size() + " requests are") + " not served yet ("
                + String.join(", ", left.stream().map(q -> "request " + q.id()).toList())
                + ") and would be dropped";
    }

    @Override
    protected String leftUndone() {
        List<Request> left = es.requests().outstanding();
        return left.isEmpty() ? null : "leaving with " + left.size() + " request(s) not served: "
                + String.join(", ", left.stream().map(q -> "request " + q.id() + " (" + q.service() + ")").toList());
    }

    @Override
    protected void waitFor(List<String> a) {
        Thread.interrupted(); // a Ctrl-C pressed before this wait must not end it
        if (a.size() > 1 || (a.size() == 1 && (number(a.get(0)) == null || number(a.get(0)) <= 0))) {
            io.println("wait takes nothing or a positive number of simulated seconds: wait, or wait 30");
            return;
        }
        if (a.size() == 1) {
            double until = simSeconds() + number(a.get(0));
            while (simSeconds() < until) {
                if (!pause()) {
                    return;
                }
            }
            io.println("[" + clock() + "] waited " + a.get(0) + " s");
            return;
        }
        while (!finished()) {
            String blocker = waitBlocker();
            if (blocker != null) {
                io.println(blocker);
                return;
            }
            if (!pause()) {
                return;
            }
        }
        io.println("[" + clock() + "] the robot is idle at its start point, nothing outstanding");
    }

    /** @return false when the person stopped the wait (Ctrl-C on a terminal interrupts the console thread) */
    private boolean pause() {
        try {
            Thread.sleep(POLL_MS);
            return true;
        } catch (InterruptedException e) {
            io.println("[" + clock() + "] wait stopped; the robot carries on");
            return false;
        }
    }

    /** @return true when the robot is at its start with nothing left to do */
    private boolean finished() {
        // Not started with nothing asked for is done too: there is nothing to wait for.
        return es.requests().outstanding().isEmpty() && (idleAtStart || !es.serviceStarted());
    }

    /** @return why waiting for the robot to finish would never end (not started, braked), or null */
    private String waitBlocker() {
        if (es.state() == SupervisorState.BRAKED) {
            return "the robot is braked, so it would wait for ever: say release first";
        }
        boolean waiting = !es.requests().outstanding().isEmpty();
        if (es.plansRounds() && waiting && idleAtStart && es.roundRequests().isEmpty()) {
            return es.requests().outstanding().size() + " request(s) wait but the robot is not out: say start first";
        }
        if (!es.serviceStarted() && waiting) {
            return "the service is not started, so nothing would happen: say start first";
        }
        return null;
    }

    @Override
    protected double simSeconds() {
        return es.robot().time();
    }

    @Override
    protected void activate() {
        es.activate();
    }

    @Override
    protected void shutdown() {
        es.shutdown();
    }

    private String statusOf(long id) {
        return es.requests().all().stream().filter(e -> e.request().id() == id).findFirst()
                .map(e -> e.status().name().toLowerCase(Locale.ROOT)).orElse("unknown");
    }
}
