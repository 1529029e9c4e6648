package kbh.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLongArray;
import kbh.controller.Controller;
import kbh.fleet.Assigner;
import kbh.fleet.Fleet;
import kbh.fleet.PolicyAssigner;
import kbh.memory.MemoryManager;
import kbh.planner.FleetPolicy;
import kbh.planner.KBPlanner;
import kbh.planner.MemoryFacts;
import kbh.sim.RobotState;
import kbh.sim.SimFloor;
import kbh.sim.SimWorld;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.PlannerLane;
import kbh.supervisor.RequestManager;
import kbh.supervisor.SupervisorState;
import kbh.util.EventKind;
import kbh.util.Timeline;
import kbh.world.WorldModel;

/**
 * Runs a scenario on a world with several robots (a fleet): one Executive Supervisor per robot, all on one
 * floor and one planner lane, the fleet policy deciding which robot serves which request. The timeline is every
 * robot's, each event under its robot's name, in simulated time; the same scenario gives the same timeline.
 */
public final class FleetScenarioRunner {
    private FleetScenarioRunner() {
    }

    /**
     * @param memory the memory the robots learn from and write to (the fleet's one); the caller closes it
     * @throws ScenarioFileException naming the line of a verb a fleet does not play, or a robot that does not start
     *     at the Policy-Base's start point
     */
    public static ScenarioResult run(ScenarioScript script, KBPlanner kb, Path worldFile, MemoryManager memory)
            throws InterruptedException {
        return run(script, kb, worldFile, memory, PolicyAssigner::new).result();
    }

    /**
     * A fleet run's result, and how long each of the fleet's decisions took (wall-clock nanoseconds).
     *
     * @param result the timeline and report
     * @param decisionNanos each decision's wall-clock time, in the order made
     * @param askedBy who asked each request the fleet took, by id
     */
    public record Run(ScenarioResult result, List<Long> decisionNanos, Map<Long, String> askedBy) {
    }

    /**
     * @param rule the rule that names the robot of each request, made on the Policy-Base's fleet policy (the
     *     fleet benchmark's baselines; a fleet otherwise runs the policy's own)
     */
    public static Run run(ScenarioScript script, KBPlanner kb, Path worldFile, MemoryManager memory,
            java.util.function.Function<FleetPolicy, Assigner> rule) throws InterruptedException {
        memory.teach(new MemoryFacts(kb));
        WorldModel world = Worlds.withWalkers(WorldModel.load(worldFile), script.walkers());
        FleetPolicy policy = new FleetPolicy(kb);
        List<SimWorld> sims = SimFloor.fleet(world);
        PlannerLane lane = new PlannerLane();
        List<Fleet.Member> members = new ArrayList<>();
        Map<String, TrajectoryRecorder> paths = new java.util.LinkedHashMap<>();
        SecretaryDesk desk = null; // the office's one desk: each cast reads the same script's objects onto its own
        for (SimWorld sim : sims) {
            // Each robot's setting sees the world with itself as the robot: it returns to its own start.
            ScenarioCast cast = ScenarioCast.of(script, kb, world.asSeenBy(sim.start()));
            if (desk == null && cast.setting().plansRounds()) {
                desk = cast.desk();
            }
            startsAtTheStartPoint(sim, cast.setting(), worldFile);
            Controller controller = new Controller(sim);
            ExecutiveSupervisor es = new ExecutiveSupervisor(cast.setting(), controller, new Timeline(),
                    memory, lane);
            es.confirmHandOvers(script.handOversConfirmed());
            members.add(new Fleet.Member(sim.start().name(), es, sim));
            TrajectoryRecorder path = new TrajectoryRecorder();
            controller.addStepObserver(path);
            paths.put(sim.start().name(), path);
        }
        Timeline fleetLine = new Timeline();
        Fleet fleet = new Fleet(members, lane, policy, rule.apply(policy), fleetLine);
        FleetHri hri = new FleetHri(script.actions(), fleet, fleetLine, desk);
        SimFloor floor = sims.get(0).floor();
        AtomicLongArray idleAt = new AtomicLongArray(members.size());
        for (int i = 0; i < members.size(); i++) {
            int robot = i;
            idleAt.set(i, -1);
            members.get(i).supervisor().onIdleAtStart(() -> idleAt.set(robot, floor.steps()));
        }
        CountDownLatch finished = new CountDownLatch(1);
        boolean[] timedOut = {false};
        boolean[] failed = {false};
        floor.addStepObserver(() -> {
            if (finished.getCount() == 0) {
                return;
            }
            long now = Math.round(floor.time() * 1000);
            String end = null;
            try {
                hri.afterStep(now);
                fleet.settle();
            } catch (RuntimeException e) {
                // Not on a robot's thread: the run stops here, and says why.
                end = "Scenario stopped: the fleet failed (" + kbh.util.Failures.describe(e) + ")";
                failed[0] = true;
                fleetLine.add(now, EventKind.FAULT, end);
            }
            if (end == null && now >= script.timeLimitMillis()) {
                timedOut[0] = true;
                fleetLine.add(now, EventKind.TIME_LIMIT, "Scenario time limit reached; stopping");
            } else if (end == null && (!hri.done() || !everyRobotDone(members, hri, idleAt, floor.steps()))) {
                return;
            }
            fleet.end();
            members.forEach(m -> m.supervisor().haltSimulation());
            finished.countDown();
        });
        members.forEach(m -> m.supervisor().activate());
        long guard = System.nanoTime() + TimeUnit.MINUTES.toNanos(30);
        while (!finished.await(100, TimeUnit.MILLISECONDS)) {
            if (members.stream().noneMatch(m -> m.supervisor().robotControllerRunning())
                    || System.nanoTime() > guard) {
                break; // every robot's thread ended (its fault is on its timeline), or the wall-clock guard
            }
        }
        members.forEach(m -> m.supervisor().shutdown());
        lane.shutdown();
        List<String> report = report(fleet, members);
        report.addAll(hri.refused());
        String title = script.kind() + " scenario " + script.file().getFileName() + " on " + worldFile.getFileName()
                + " with the Policy-Base " + kb.policyDir().getFileName() + ", a fleet of " + members.size() + " robots";
        boolean refused = !hri.refused().isEmpty() || fleet.holders().keySet().stream().map(fleet::entry)
                .anyMatch(e -> e == null || e.status() == RequestManager.Status.REFUSED
                        || e.status() == RequestManager.Status.FAILED);
        RobotState first = members.get(0).supervisor().robot();
        Map<String, List<kbh.world.Point2>> driven = new java.util.LinkedHashMap<>();
        paths.forEach((name, path) -> driven.put(name, path.points()));
        return new Run(new ScenarioResult(title, timeline(fleetLine, members), report, List.of(), world, first,
                !timedOut[0] && !failed[0], refused, List.of(), driven),
                fleet.decisionNanos(), fleet.askedBy());
    }

    /**
     * A fleet's robot returns to its own start pose, which must stand in front of the Policy-Base's start location
     * (the hospital's robot_start_location/1): else it would take the location itself for its start, and all the
     * fleet's robots would return into one room.
     */
    private static void startsAtTheStartPoint(SimWorld sim, kbh.supervisor.Setting setting, Path worldFile) {
        kbh.world.Place start = setting.startPoint();
        if (Math.hypot(start.x() - sim.start().x(), start.y() - sim.start().y()) > 1e-6) {
            throw new ScenarioFileException(worldFile.getFileName() + ": robot " + sim.start().name() + " starts at ("
                    + sim.start().x() + ", " + sim.start().y() + "), not in front of " + start.name() + ", the"
                    + " Policy-Base's start point: every robot of a fleet starts in front of it");
        }
    }

    /** Every robot idles at its start with nothing to serve, or stands stopped with no release to come. */
    private static boolean everyRobotDone(List<Fleet.Member> members, FleetHri hri, AtomicLongArray idleAt, long step) {
        for (int i = 0; i < members.size(); i++) {
            Fleet.Member m = members.get(i);
            boolean stoppedForGood = m.supervisor().state() == SupervisorState.BRAKED && !hri.releaseAhead(m.name());
            boolean idle = idleAt.get(i) >= step - 1 && m.supervisor().serviceStarted()
                    && m.supervisor().requests().outstanding().isEmpty();
            if (!stoppedForGood && !idle) {
                return false;
            }
        }
        return true;
    }

    /** The fleet's decisions and every robot's events, each under its robot's name, in simulated time. */
    private static List<Timeline.Event> timeline(Timeline fleetLine, List<Fleet.Member> members) {
        List<Timeline.Event> all = new ArrayList<>(fleetLine.events());
        for (Fleet.Member m : members) {
            for (Timeline.Event e : m.supervisor().timeline().events()) {
                all.add(new Timeline.Event(e.simMillis(), e.kind(), m.name() + ": " + e.text(), e.requestId()));
            }
        }
        all.sort(Comparator.comparingLong(Timeline.Event::simMillis)); // stable: the fleet's first, then r1, r2, ...
        return all;
    }

    /** What became of each request, at the robot that held it last; then where each robot stands. */
    private static List<String> report(Fleet fleet, List<Fleet.Member> members) {
        List<String> out = new ArrayList<>();
        for (Map.Entry<Long, String> h : fleet.holders().entrySet()) {
            RequestManager.Entry e = fleet.entry(h.getKey());
            if (e == null) {
                out.add("request " + h.getKey() + ": never served -- " + fleet.decisions().get(h.getKey()));
            } else {
                out.add(h.getValue() + ": " + fleet.robot(h.getValue()).supervisor().setting().words().report(e));
            }
        }
        for (Fleet.Member m : members) {
            RobotState s = m.supervisor().robot();
            out.add(String.format(java.util.Locale.ROOT, "%s at (%.2f, %.2f), %s", m.name(), s.x(), s.y(),
                    m.supervisor().state() == SupervisorState.BRAKED ? "braked" : "in service"));
        }
        return out;
    }
}
