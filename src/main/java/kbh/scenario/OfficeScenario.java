package kbh.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import kbh.sim.SimWorld;
import kbh.supervisor.OfficeSupervisor;
import kbh.supervisor.SupervisorState;
import kbh.supervisor.Timeline;
import kbh.world.WorldModel;

/**
 * Runs the office object-delivery scenario of section 5.2.4 headless, through
 * the office's Executive Supervisor and its four threads: the secretary
 * enters the objects, the KB Planner plans, the robot delivers following the
 * execution-time policies and returns to the secretary's desk.
 */
public final class OfficeScenario {
    private OfficeScenario() {
    }

    /**
     * @return the timeline and report of the run
     */
    public static ScenarioResult run(ScenarioScript script, KBPlanner kb, Path worldFile) throws InterruptedException {
        OfficePlanner planner = new OfficePlanner(kb);
        List<Person> persons = new ArrayList<>();
        for (Person p : planner.persons()) {
            boolean absent = script.absent().contains(p.id());
            persons.add(absent ? new Person(p.id(), p.name(), p.designation(), p.employmentStart(), p.room(), "Absent") : p);
        }
        for (String id : script.absent()) {
            if (persons.stream().noneMatch(p -> p.id().equals(id))) {
                throw new ScenarioFileException(script.file() + ": 'absent " + id + "' names nobody in the person database");
            }
        }
        planner.setPersons(persons);
        WorldModel world = Worlds.withWalkers(WorldModel.load(worldFile), script.walkers());
        SimWorld sim = new SimWorld(world);
        Controller controller = new Controller(sim);
        Timeline timeline = new Timeline();
        HospitalScenario.TrajectoryRecorder path = new HospitalScenario.TrajectoryRecorder();
        controller.addStepObserver(path);

        List<DeliveryObject> objects = new ArrayList<>(script.objects() == null ? List.of()
                : DeliveryObject.read(script.objects()));
        long startAt = -1;
        for (ScenarioAction a : script.actions()) {
            if (a.verb().equals("object")) {
                objects.add(OfficeObjects.parse(a));
            } else if (a.verb().equals("start")) {
                startAt = a.millis();
            }
        }
        java.util.Set<Long> ids = new java.util.HashSet<>();
        for (DeliveryObject o : objects) {
            if (!ids.add(o.id())) {
                throw new ScenarioFileException(script.file() + ": object id " + o.id()
                        + " is given twice; every object needs its own id");
            }
        }
        if (startAt < 0) {
            throw new ScenarioFileException(script.file() + ": the office scenario needs an 'at hh:mm:ss start' line");
        }
        OfficeSupervisor es = new OfficeSupervisor(planner, controller, timeline);
        List<String> report = new ArrayList<>();
        boolean[] refused = {false};
        boolean[] failed = {false};
        CountDownLatch finished = new CountDownLatch(1);
        Runnable finish = () -> {
            es.haltSimulation();
            finished.countDown();
        };
        controller.addStepObserver(new SecretaryAtTheDesk(startAt, es, objects, result -> {
            report.addAll(result.report());
            failed[0] = es.state() == SupervisorState.BRAKED;
            finish.run();
        }, reason -> {
            report.add("refused: " + reason);
            refused[0] = true;
            finish.run();
        }));
        boolean[] timedOut = {false};
        controller.addStepObserver(s -> {
            if (finished.getCount() > 0 && s.time() * 1000 >= script.timeLimitMillis()) {
                timedOut[0] = true;
                timeline.add(millis(s), "time_limit", "Scenario time limit reached; stopping");
                finish.run();
            }
        });
        es.activate();
        // The simulated time limit ends every run; this wall-clock guard only catches a hung thread.
        boolean ended = finished.await(30, TimeUnit.MINUTES);
        if (!ended) {
            timeline.add(millis(sim), "time_limit", "Wall-clock guard of 30 min reached");
        }
        boolean done = ended && !timedOut[0];
        es.shutdown();
        String title = "office scenario " + script.file().getFileName() + " on " + worldFile.getFileName()
                + " with the Policy-Base " + kb.policyDir().getFileName();
        return new ScenarioResult(title, timeline.events(), report, path.points(), world, sim.robotState(), done && !failed[0],
                refused[0] || failed[0]);
    }

    static long millis(SimWorld sim) {
        return Math.round(sim.time() * 1000);
    }
}
