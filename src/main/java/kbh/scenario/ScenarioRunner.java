package kbh.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import kbh.controller.Controller;
import kbh.memory.MemoryManager;
import kbh.planner.KBPlanner;
import kbh.planner.MemoryFacts;
import kbh.sim.SimWorld;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestManager;
import kbh.supervisor.Setting;
import kbh.supervisor.SupervisorState;
import kbh.util.Timeline;
import kbh.world.WorldModel;

/**
 * Runs a scenario headless — the thesis's hospital (section 5.3.4) or office
 * (5.2.4) one, or a user's own file — through the one Executive Supervisor
 * and its four threads on the simulated world, as fast as the machine allows.
 */
public final class ScenarioRunner {
    private ScenarioRunner() {
    }

    /**
     * @param script the scenario
     * @param kb the loaded Policy-Base of the scenario's setting
     * @param worldFile the world to run in
     * @return the timeline and report
     */
    public static ScenarioResult run(ScenarioScript script, KBPlanner kb, Path worldFile) throws InterruptedException {
        try (MemoryManager memory = MemoryManager.empty()) {
            return run(script, kb, worldFile, memory);
        }
    }

    /**
     * Runs a scenario with a Memory Manager: the run's experiences are archived in it, and what it learned before
     * is recalled before each planning call (the Policy-Base sees it as memory_facts).
     *
     * @param memory the memory to learn from and to write to; the caller closes it
     */
    public static ScenarioResult run(ScenarioScript script, KBPlanner kb, Path worldFile, MemoryManager memory)
            throws InterruptedException {
        return run(script, kb, worldFile, memory, PoseTrace.DEFAULT_MILLIS);
    }

    /**
     * @param traceEveryMillis simulated time between two poses of the result's pose trace (whole physics steps;
     *     see {@link PoseTrace#checkedMillis})
     */
    public static ScenarioResult run(ScenarioScript script, KBPlanner kb, Path worldFile, MemoryManager memory,
            long traceEveryMillis) throws InterruptedException {
        memory.teach(new MemoryFacts(kb));
        WorldModel world = Worlds.withWalkers(WorldModel.load(worldFile), script.walkers());
        boolean office = script.contract() == kbh.planner.SettingFolder.Contract.OBJECTS;
        ScenarioCast cast = ScenarioCast.of(script, kb, world);
        Setting setting = cast.setting();
        SimWorld sim = new SimWorld(world);
        Controller controller = new Controller(sim);
        Timeline timeline = new Timeline();
        ExecutiveSupervisor es = new ExecutiveSupervisor(setting, controller, timeline, memory);
        es.confirmHandOvers(script.handOversConfirmed());

        ScriptedHri hri = new ScriptedHri(script.actions(), es, timeline, cast.desk(), cast.attendance());
        TrajectoryRecorder path = new TrajectoryRecorder();
        PoseTrace poses = new PoseTrace(traceEveryMillis);
        CountDownLatch finished = new CountDownLatch(1);
        boolean[] timedOut = {false};
        boolean[] faulted = {false};
        timeline.onEvent(e -> {
            if (e.kind() == kbh.util.EventKind.FAULT) {
                faulted[0] = true;
            }
        });
        controller.addStepObserver(hri);
        controller.addStepObserver(path);
        controller.addStepObserver(poses);
        boolean[] stopped = {false};
        controller.addStepObserver(s -> {
            if (finished.getCount() > 0 && faulted[0] && !hri.releaseAhead()) {
                // Nobody at a scripted panel will release the brake: end the run now, not at its time limit.
                timeline.add(Math.round(s.time() * 1000), kbh.util.EventKind.TIME_LIMIT, "Scenario stopped: the robot is braked by a"
                        + " fault and the scenario releases no brake");
                es.haltSimulation();
                finished.countDown();
            } else if (finished.getCount() > 0 && !faulted[0] && hri.done() && !hri.releaseAhead()
                    && es.state() == SupervisorState.BRAKED) {
                // A scripted stop or brake that nothing releases: the run is over where the robot stands.
                stopped[0] = true;
                timeline.add(Math.round(s.time() * 1000), kbh.util.EventKind.STOPPED, "Scenario ended: the robot stands braked and"
                        + " the scenario releases no brake; what is left stays on record");
                es.haltSimulation();
                finished.countDown();
            } else if (finished.getCount() > 0 && !faulted[0] && !office && hri.done() && !es.serviceStarted()) {
                // Every action is played and none started the robot (the door refused the start): nothing more
                // can happen, so the run ends here rather than at its time limit.
                stopped[0] = true;
                timeline.add(Math.round(s.time() * 1000), kbh.util.EventKind.STOPPED, "Scenario ended: every action is played and"
                        + " none started the robot; what is left stays on record");
                es.haltSimulation();
                finished.countDown();
            } else if (finished.getCount() > 0 && s.time() * 1000 >= script.timeLimitMillis()) {
                timedOut[0] = true;
                timeline.add(Math.round(s.time() * 1000), kbh.util.EventKind.TIME_LIMIT, "Scenario time limit reached; stopping");
                es.haltSimulation();
                finished.countDown();
            }
        });
        es.onIdleAtStart(() -> {
            boolean done = office ? es.visitsAhead().isEmpty()
                    : es.requests().outstanding().isEmpty() && es.serviceStarted();
            if (hri.done() && done) {
                es.haltSimulation();
                finished.countDown();
            }
        });
        es.activate();
        // The simulated time limit ends every run; the wall clock only catches a robot thread that died or hung.
        long guard = System.nanoTime() + TimeUnit.MINUTES.toNanos(30);
        while (!finished.await(100, TimeUnit.MILLISECONDS)) {
            if (!es.robotControllerRunning()) {
                faulted[0] = true; // its fault is on the timeline already
                break;
            }
            if (System.nanoTime() > guard) {
                timeline.add(Math.round(sim.time() * 1000), kbh.util.EventKind.TIME_LIMIT, "Wall-clock guard of 30 min reached");
                break;
            }
        }
        boolean braked = es.state() == SupervisorState.BRAKED;
        es.shutdown();
        List<String> report = new ArrayList<>();
        if (hri.refusal() != null) {
            report.add("refused: " + hri.refusal());
        }
        for (RequestManager.Entry e : es.requests().all()) {
            report.add(setting.words().report(e));
        }
        report.addAll(hri.refusedAtTheHriPanel());
        String title = script.kind() + " scenario " + script.file().getFileName() + " on " + worldFile.getFileName()
                + " with the Policy-Base " + kb.policyDir().getFileName();
        // Exit 1 when a request was refused or failed (README, "Exit codes"), in every setting.
        // An office round cut short by a fault is a failed run; one the scenario stopped is what it asked for.
        boolean cutShort = office && braked && !stopped[0];
        boolean refused = hri.refusal() != null || cutShort || !hri.refusedAtTheHriPanel().isEmpty()
                || es.requests().all().stream().anyMatch(e -> e.status() == RequestManager.Status.REFUSED
                        || e.status() == RequestManager.Status.FAILED);
        return new ScenarioResult(title, timeline.events(), report, path.points(), world, es.robot(),
                !timedOut[0] && !faulted[0] && !cutShort, refused, poses.poses());
    }
}
