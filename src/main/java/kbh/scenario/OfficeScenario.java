package kbh.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.service.OfficeDeliveryMission;
import kbh.sim.SimWorld;
import kbh.supervisor.Timeline;
import kbh.world.WorldModel;

/**
 * Runs the office object-delivery scenario of section 5.2.4 headless: the
 * secretary enters the objects, the KB Planner plans, the robot delivers
 * following the execution-time policies and returns to the secretary's desk.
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
        final long startMillis = startAt;
        List<String> report = new ArrayList<>();
        boolean[] done = {false};
        boolean[] refused = {false};
        boolean[] failed = {false};
        Thread robot = new Thread(() -> {
            try {
                controller.idle(startMillis / 1000.0);
                timeline.add(millis(sim), "request", "The secretary requests the delivery of " + objects.size()
                        + " object(s)");
                planner.setObjects(objects);
                DeliveryPlan plan = planner.plan();
                if (!plan.valid()) {
                    timeline.add(millis(sim), "refused", "Request refused before the robot moves: " + plan.reason());
                    report.add("refused: " + plan.reason());
                    refused[0] = true;
                } else {
                    timeline.add(millis(sim), "plan", "Plan: persons " + plan.persons() + ", locations "
                            + plan.locations());
                    OfficeDeliveryMission mission = new OfficeDeliveryMission(kb, controller, world, timeline);
                    report.addAll(mission.run(objects).report());
                }
                done[0] = true;
            } catch (RuntimeException e) {
                // A policy that fails or runs too long, a plan the world cannot carry out: say so, stop safely.
                controller.emergencyStop();
                timeline.add(millis(sim), "fault", "Robot stopped: " + e.getMessage());
                report.add("failed: " + e.getMessage());
                failed[0] = true;
            }
        }, "robot-controller");
        robot.start();
        robot.join();
        String title = "office scenario " + script.file().getFileName() + " on " + worldFile.getFileName()
                + " with the Policy-Base " + kb.policyDir().getFileName();
        return new ScenarioResult(title, timeline.events(), report, path.points(), world, sim.robotState(), done[0], refused[0] || failed[0]);
    }

    static long millis(SimWorld sim) {
        return Math.round(sim.time() * 1000);
    }
}
