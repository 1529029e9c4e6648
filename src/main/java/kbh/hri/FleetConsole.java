package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;
import kbh.fleet.Fleet;
import kbh.sim.SimFloor;
import kbh.supervisor.Ack;
import kbh.supervisor.CancelResult;
import kbh.supervisor.Door;
import kbh.supervisor.EmergencyBrake;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.PlannerLane;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.supervisor.SupervisorState;
import kbh.util.Timeline;

/**
 * The HRI Panel of a fleet: one console for every robot of the world, under one Policy-Base. A request goes to
 * the fleet, whose policy names the robot (fleet_policy.P); status lists each robot; brake and release take a
 * robot's name, or act on all; schedule and start reach every robot; why gives the fleet policy's words, then each
 * robot's plan explained. What the fleet decides runs on the floor's stepping thread, as in a fleet's scenario:
 * the console posts it, and the step after it is carried out answers.
 */
public final class FleetConsole extends Console {
    private static final long POLL_MS = 5;

    private final Fleet fleet;
    private final PlannerLane lane;
    private final SimFloor floor;
    private final RequestLine line;
    private final kbh.fleet.FloorDesk desk;

    /**
     * @param fleet the fleet, its supervisors not yet activated
     * @param lane the planner lane its supervisors share (shut down with them)
     * @param fleetLine the fleet's own timeline, where its decisions are said
     */
    public FleetConsole(ConsoleIo io, Fleet fleet, PlannerLane lane, Timeline fleetLine) {
        super(io, fleet.robots().get(0).sim().model());
        this.fleet = fleet;
        this.lane = lane;
        this.floor = fleet.robots().get(0).sim().floor();
        this.line = RequestLine.of(first(), () -> user);
        fleetLine.onEvent(this::printEvent);
        for (Fleet.Member m : fleet.robots()) {
            m.supervisor().timeline().onEvent(e -> io.event("[" + e.clock() + "] " + m.name() + ": " + e.text()));
        }
        desk = new kbh.fleet.FloorDesk(fleet, e -> io.event("[" + clock() + "] the fleet could not hand on requests ("
                + kbh.util.Failures.describe(e) + "); each robot keeps what it holds"));
    }

    private ExecutiveSupervisor first() {
        return fleet.robots().get(0).supervisor();
    }

    private <T> T onFloor(Supplier<T> work) {
        return desk.onFloor(work);
    }

    @Override
    protected String banner() {
        return "Welcome to Knowledge-Based Human-Centered Robot (KBH) services at " + first().setting().title() + " ("
                + world.source().getFileName() + "): a fleet of " + fleet.robots().size() + " robots, "
                + String.join(", ", names()) + ".";
    }

    private List<String> names() {
        return fleet.robots().stream().map(Fleet.Member::name).toList();
    }

    @Override
    protected Map<String, String> people() {
        return first().setting().people();
    }

    @Override
    protected RequestLine requestLine() {
        return line;
    }

    /** What the fleet did with a request: the door's answer, and the robot that holds it (null for none). */
    private record Taken(Ack ack, String robot, String decision) {
    }

    @Override
    protected void request(List<String> a) {
        RequestLine.Read read = line.read(a, user);
        if (read.error() != null) {
            io.println(read.error());
            return;
        }
        RequestForm form = read.filled().form(user);
        Taken t = onFloor(() -> {
            fleet.settle(); // every brake given before this line is known to the fleet when it decides
            Ack ack = fleet.submit(form);
            long id = ack.requestId();
            return new Taken(ack, fleet.holders().get(id), fleet.decisions().get(id));
        });
        if (t.ack().accepted()) {
            io.println("request " + t.ack().requestId() + " accepted"
                    + (t.robot() == null ? "; it waits for a robot that may take it" : " by " + t.robot())
                    + (t.decision() == null ? "" : " (" + t.decision() + ")"));
        } else if (t.ack().requestId() == 0) {
            io.println("request refused: " + t.ack().message()); // a refusal with an id is on its robot's timeline
        }
    }

    @Override
    protected void schedule() {
        everyRobot(m -> m.supervisor().schedule(actingUser()).join());
    }

    @Override
    protected void reschedule() {
        everyRobot(m -> m.supervisor().reschedule(actingUser()).join());
    }

    @Override
    protected void start() {
        everyRobot(m -> m.supervisor().startService(actingUser()).join());
    }

    @Override
    protected void stop() {
        everyRobot(m -> m.supervisor().stopService(actingUser()).join());
    }

    @Override
    protected void brake(String reason) {
        everyRobot(m -> m.supervisor().brake(actingUser(), reason).join());
    }

    @Override
    protected void release() {
        everyRobot(m -> m.supervisor().release(actingUser(), "asked by " + who()).join());
    }

    /** brake ROBOT [why] and release ROBOT: that robot alone; the fleet hands on what it may at the next step. */
    @Override
    protected void robotCommand(String command, List<String> args) {
        Fleet.Member m = fleet.robot(args.get(0));
        if (m == null) {
            io.println(command + " takes a robot of the fleet (" + String.join(", ", names()) + "), or nothing for"
                    + " all of them; '" + kbh.util.Printable.inLine(args.get(0)) + "' is none");
            return;
        }
        String reason = args.size() > 1 ? String.join(" ", args.subList(1, args.size())) : "asked by " + who();
        Door.Answer<Boolean> a = command.equals("brake") ? m.supervisor().brake(actingUser(), reason).join()
                : m.supervisor().release(actingUser(), reason).join();
        if (!a.allowed()) {
            io.println(a.refusal().sentence());
        } else if (!a.value()) {
            io.println(m.name() + (command.equals("brake") ? " is already braked" : " is not braked"));
        }
    }

    /** Gives a command to each robot; a refusal of the door (the same for every robot) is said once. */
    private void everyRobot(java.util.function.Function<Fleet.Member, Door.Answer<?>> command) {
        for (Fleet.Member m : fleet.robots()) {
            Door.Answer<?> a = command.apply(m);
            if (!a.allowed()) {
                io.println(a.refusal().sentence());
                return;
            }
        }
    }

    /** STOP: every robot of the fleet. */
    @Override
    protected EmergencyBrake emergencyBrake() {
        return new EmergencyBrake() {
            @Override
            public CompletableFuture<Boolean> brake(String reason) {
                return all(m -> m.supervisor().brake(reason));
            }

            @Override
            public CompletableFuture<Boolean> release(String reason) {
                return all(m -> m.supervisor().release(reason));
            }
        };
    }

    private CompletableFuture<Boolean> all(java.util.function.Function<Fleet.Member, CompletableFuture<Boolean>> f) {
        List<CompletableFuture<Boolean>> each = fleet.robots().stream().map(f).toList();
        return CompletableFuture.allOf(each.toArray(CompletableFuture[]::new))
                .thenApply(v -> each.stream().anyMatch(CompletableFuture::join));
    }

    /** A cancel on the stepping thread, so that no hand-on moves the request meanwhile; null: nobody has it. */
    @Override
    protected void cancel(long id) {
        CancelResult r = onFloor(() -> {
            fleet.settle();
            if (fleet.waiting().containsKey(id)) {
                return fleet.withdrawWaiting(id, who());
            }
            Fleet.Member m = holderNow(id);
            return m == null ? null : m.supervisor().cancel(id, who()).join();
        });
        if (r == null) {
            io.println("no robot of the fleet holds request " + id + "; status lists them");
            return;
        }
        switch (r) {
            case CANCELLED -> { } // the robot's timeline says it
            case UNKNOWN -> io.println("there is no request " + id + "; status lists them");
            case NOT_OUTSTANDING -> io.println("request " + id + " is not outstanding; nothing to cancel");
            case NOT_ALLOWED -> io.println(who() + " may not withdraw request " + id + " (the Policy-Base's"
                    + " cancellation policy)");
            default -> throw new IllegalStateException("unknown cancel result " + r);
        }
    }

    /** What a confirmed hand-over came to, at the robot that holds the request (null: none holds it). */
    private record Confirmed(String robot, Door.Answer<kbh.supervisor.HandOverResult> answer) {
    }

    @Override
    protected void received(long id) {
        Confirmed c = onFloor(() -> {
            Fleet.Member m = holderNow(id);
            return m == null ? null : new Confirmed(m.name(), m.supervisor().confirmHandOver(actingUser(), id, who()));
        });
        if (c == null) {
            io.println("no robot of the fleet holds request " + id + "; status lists them");
        } else if (!c.answer().allowed()) {
            io.println(c.answer().refusal().sentence());
        } else if (c.answer().value() == kbh.supervisor.HandOverResult.NOT_AWAITED) {
            io.println(c.robot() + " is not waiting at a hand-over of request " + id);
        }
    }

    /** @return the robot that holds a request now, or null (stepping thread) */
    private Fleet.Member holderNow(long id) {
        String name = fleet.holders().get(id);
        return name == null ? null : fleet.robot(name);
    }

    @Override
    protected void why(Long id) {
        Map<Long, String> decisions = onFloor(() -> new java.util.TreeMap<>(fleet.decisions()));
        Map<Long, String> held = onFloor(() -> new java.util.TreeMap<>(fleet.holders())); // null: waits for a robot
        if (id != null && !decisions.containsKey(id)) {
            io.println("there is no request " + id + "; status lists them"); // as the robot's own console says it
            return;
        }
        decisions.entrySet().stream().sorted(Map.Entry.comparingByKey())
                .filter(d -> id == null || d.getKey().equals(id))
                .forEach(d -> io.println("  fleet: " + d.getValue()));
        for (Fleet.Member m : fleet.robots()) {
            if (id != null && !m.name().equals(held.get(id))) {
                continue;
            }
            for (String s : m.supervisor().explain().join()) {
                io.println("  " + m.name() + ": " + s);
            }
        }
    }

    @Override
    protected List<String> statusLines() {
        List<String> out = new ArrayList<>();
        out.add("[" + clock() + "] a fleet of " + fleet.robots().size() + " robots"
                + (user == null ? "" : "; logged in: " + user));
        for (Fleet.Member m : fleet.robots()) {
            ExecutiveSupervisor es = m.supervisor();
            out.add("  " + m.name() + ": state " + es.state() + (es.serviceStarted() ? "" : " (service not started)")
                    + "; " + whereIs(es.robot()) + "; doing: " + es.activity());
        }
        Map<Long, String> held = onFloor(() -> new java.util.TreeMap<>(fleet.holders()));
        Map<Long, String> said = onFloor(() -> new java.util.TreeMap<>(fleet.decisions()));
        held.forEach((id, robot) -> {
            if (robot == null) {
                out.add("  request " + id + ": waits for a robot (" + said.get(id) + ")");
                return;
            }
            RequestManager.Entry e = fleet.robot(robot).supervisor().requests().entry(id);
            if (e != null) {
                out.add("  " + robot + ": " + fleet.robot(robot).supervisor().setting().words().report(e));
            }
        });
        return out;
    }


    @Override
    protected String progress() {
        List<String> each = new ArrayList<>();
        for (Fleet.Member m : fleet.robots()) {
            each.add(m.name() + " " + m.supervisor().activity());
        }
        return String.join("; ", each);
    }

    /** wait: until no robot has anything outstanding; wait N: N simulated seconds. */
    @Override
    protected void waitFor(List<String> a) {
        Long seconds = a.size() == 1 ? number(a.get(0)) : null;
        if (a.size() > 1 || (a.size() == 1 && (seconds == null || seconds < 1 || seconds > 86_400))) {
            io.println("wait takes nothing (until every robot is done) or seconds from 1 to 86400: wait, or wait 30");
            return;
        }
        double until = simSeconds() + (seconds == null ? 0 : seconds);
        while (seconds != null ? simSeconds() < until : !allDone()) {
            if (fleet.robots().stream().noneMatch(m -> m.supervisor().robotControllerRunning())) {
                io.println("no robot of the fleet runs any more; nothing to wait for");
                return;
            }
            try {
                Thread.sleep(POLL_MS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /** @return whether every robot has nothing outstanding, or stands braked (a request that waits, waits) */
    private boolean allDone() {
        return fleet.robots().stream().allMatch(m -> m.supervisor().state() == SupervisorState.BRAKED
                || m.supervisor().requests().outstanding().isEmpty());
    }

    /** @return how many requests wait for a robot that may take them */
    private int waitingCount() {
        try {
            return onFloor(() -> fleet.waiting().size());
        } catch (IllegalStateException e) {
            return 0; // the floor no longer steps: no robot runs to take them either
        }
    }

    @Override
    protected double simSeconds() {
        return floor.time();
    }

    @Override
    protected String leftUndone() {
        long left = fleet.robots().stream().mapToLong(m -> m.supervisor().requests().outstanding().size()).sum()
                + waitingCount();
        return left == 0 ? null : left + " request(s) were not served when the console closed";
    }

    @Override
    protected String leaveQuestion() {
        String left = leftUndone();
        return left == null ? null : left.replace(" were not served when the console closed", " are not served yet");
    }

    @Override
    protected void activate() {
        fleet.robots().forEach(m -> m.supervisor().activate());
    }

    @Override
    protected void shutdown() {
        fleet.end();
        fleet.robots().forEach(m -> m.supervisor().shutdown());
        lane.shutdown();
    }
}
