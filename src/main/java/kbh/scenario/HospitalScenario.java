package kbh.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.sim.SimWorld;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestManager;
import kbh.supervisor.Timeline;
import kbh.world.Place;
import kbh.world.Point2;
import kbh.world.WorldModel;

/**
 * Runs the hospital patient-care scenario of section 5.3.4 (or a user's own
 * hospital scenario file) headless: the whole KBH system, with its four
 * threads, on the simulated world, as fast as the machine allows.
 */
public final class HospitalScenario {
    private HospitalScenario() {
    }

    /**
     * @param script the scenario
     * @param kb the loaded hospital Policy-Base
     * @param worldFile the world to run in
     * @return the timeline and report
     */
    public static ScenarioResult run(ScenarioScript script, KBPlanner kb, Path worldFile) throws InterruptedException {
        HospitalPlanner planner = new HospitalPlanner(kb);
        planner.setRequests(List.of()); // the scenario's requests, not the sample facts, are the dynamic EDB
        WorldModel world = Worlds.withWalkers(WorldModel.load(worldFile), script.walkers());
        SimWorld sim = new SimWorld(world);
        Controller controller = new Controller(sim);
        Place start = kbh.supervisor.StartPoint.resolve(kb, world);
        Timeline timeline = new Timeline();
        ExecutiveSupervisor es = new ExecutiveSupervisor(planner, controller, start, timeline);

        ScriptedHri hri = new ScriptedHri(script.actions(), es, timeline);
        TrajectoryRecorder path = new TrajectoryRecorder();
        CountDownLatch finished = new CountDownLatch(1);
        boolean[] timedOut = {false};
        ExecutiveSupervisor[] esRef = {es};
        controller.addStepObserver(hri);
        controller.addStepObserver(path);
        controller.addStepObserver(s -> {
            if (finished.getCount() > 0 && s.time() * 1000 >= script.timeLimitMillis()) {
                timedOut[0] = true;
                timeline.add(Math.round(s.time() * 1000), "time_limit", "Scenario time limit reached; stopping");
                esRef[0].haltSimulation();
                finished.countDown();
            }
        });
        es.onIdleAtStart(() -> {
            if (hri.done() && es.requests().outstanding().isEmpty() && es.serviceStarted()) {
                es.haltSimulation();
                finished.countDown();
            }
        });
        es.activate();
        // The simulated time limit ends every run; this wall-clock guard only catches a hung thread.
        if (!finished.await(30, TimeUnit.MINUTES)) {
            timeline.add(Math.round(sim.time() * 1000), "time_limit", "Wall-clock guard of 30 min reached");
        }
        es.shutdown();
        List<String> report = new ArrayList<>(report(es));
        report.addAll(hri.refusedAtTheHriPanel());
        String title = "hospital scenario " + script.file().getFileName() + " on " + worldFile.getFileName()
                + " with the Policy-Base " + kb.policyDir().getFileName();
        return new ScenarioResult(title, timeline.events(), report, path.points(), world, es.robot(), !timedOut[0], false);
    }

    private static List<String> report(ExecutiveSupervisor es) {
        List<String> out = new ArrayList<>();
        for (RequestManager.Entry e : es.requests().all()) {
            var r = e.request();
            out.add("request " + r.id() + " (" + es.describeUser(r.requestedBy()) + ": " + r.service() + " for "
                    + r.requestedFor() + ", " + r.from() + " -> " + r.to() + "): "
                    + e.status().name().toLowerCase() + (e.reason() == null ? "" : " (" + e.reason() + ")"));
        }
        return out;
    }

    /** Samples the robot's position every half second of simulated time. */
    static final class TrajectoryRecorder implements kbh.controller.StepObserver {
        private final List<Point2> points = new ArrayList<>();
        private long steps;

        @Override
        public void afterStep(SimWorld sim) {
            if (steps++ % Math.round(0.5 / SimWorld.DT) == 0) {
                var s = sim.robotState();
                synchronized (points) {
                    points.add(new Point2(s.x(), s.y()));
                }
            }
        }

        List<Point2> points() {
            synchronized (points) {
                return List.copyOf(points);
            }
        }
    }
}
