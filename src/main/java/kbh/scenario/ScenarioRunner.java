package kbh.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import kbh.controller.Controller;
import kbh.memory.MemoryManager;
import kbh.planner.KBPlanner;
import kbh.planner.MemoryFacts;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.setting.hospital.HospitalSetting;
import kbh.setting.office.OfficeSetting;
import kbh.sim.SimWorld;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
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
        boolean office = script.kind().equals("office");
        Setting setting;
        Attendance attendance;
        if (office) {
            OfficePlanner planner = officePlanner(script, kb);
            setting = new OfficeSetting(planner, world);
            attendance = Attendance.office(planner);
        } else {
            HospitalPlanner planner = new HospitalPlanner(kb);
            setting = new HospitalSetting(planner, world);
            attendance = Attendance.hospital(planner, setting::describeUser);
            hospitalAttendance(script, planner, attendance);
        }
        checkPeople(script, setting, attendance);
        SecretaryDesk desk = new SecretaryDesk(office ? objects(script, (OfficeSetting) setting) : List.of());
        SimWorld sim = new SimWorld(world);
        Controller controller = new Controller(sim);
        Timeline timeline = new Timeline();
        ExecutiveSupervisor es = new ExecutiveSupervisor(setting, controller, timeline, memory);

        ScriptedHri hri = new ScriptedHri(script.actions(), es, timeline, desk, attendance);
        TrajectoryRecorder path = new TrajectoryRecorder();
        PoseTrace poses = new PoseTrace(traceEveryMillis);
        CountDownLatch finished = new CountDownLatch(1);
        boolean[] timedOut = {false};
        boolean[] faulted = {false};
        timeline.onEvent(e -> {
            if (e.kind().equals("fault")) {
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
                timeline.add(Math.round(s.time() * 1000), "time_limit", "Scenario stopped: the robot is braked by a"
                        + " fault and the scenario releases no brake");
                es.haltSimulation();
                finished.countDown();
            } else if (finished.getCount() > 0 && !faulted[0] && hri.done() && !hri.releaseAhead()
                    && es.state() == SupervisorState.BRAKED) {
                // A scripted stop or brake that nothing releases: the run is over where the robot stands.
                stopped[0] = true;
                timeline.add(Math.round(s.time() * 1000), "stopped", "Scenario ended: the robot stands braked and"
                        + " the scenario releases no brake; what is left stays on record");
                es.haltSimulation();
                finished.countDown();
            } else if (finished.getCount() > 0 && s.time() * 1000 >= script.timeLimitMillis()) {
                timedOut[0] = true;
                timeline.add(Math.round(s.time() * 1000), "time_limit", "Scenario time limit reached; stopping");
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
                timeline.add(Math.round(sim.time() * 1000), "time_limit", "Wall-clock guard of 30 min reached");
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
            report.add(setting.reportLine(e));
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

    /** The office's KB Planner as the scenario has it: its persons file, and who is absent today. */
    private static OfficePlanner officePlanner(ScenarioScript script, KBPlanner kb) {
        OfficePlanner planner = new OfficePlanner(kb);
        if (script.persons() != null) {
            planner.setPersons(Person.read(script.persons())); // its errors name the persons file and line
        }
        List<Person> persons = new ArrayList<>();
        for (Person p : planner.persons()) {
            boolean absent = script.absent().contains(p.id());
            persons.add(absent ? new Person(p.id(), p.name(), p.designation(), p.employmentStart(), p.room(), "Absent") : p);
        }
        for (String id : script.absent()) {
            if (persons.stream().noneMatch(p -> p.id().equals(id))) {
                throw new ScenarioFileException(script.absentWhere(id) + ": 'absent " + id + "' names nobody in the"
                        + " person database");
            }
        }
        planner.setPersons(persons);
        return planner;
    }

    /** The hospital's attendance at the start: nobody absent but whom the 'absent' line names. */
    private static void hospitalAttendance(ScenarioScript script, HospitalPlanner planner, Attendance attendance) {
        boolean changes = !script.absent().isEmpty()
                || script.actions().stream().anyMatch(a -> a.verb().equals("arrive") || a.verb().equals("leave"));
        if (!planner.keepsAttendance()) {
            if (changes) {
                throw new ScenarioFileException(script.file() + ": the scenario changes who is present, but the"
                        + " Policy-Base in " + planner.kb().policyDir() + " keeps no attendance (attendance.P with"
                        + " absent/1, as in src/main/prolog/hospital/)");
            }
            return;
        }
        for (String id : script.absent()) {
            if (!attendance.knows(id)) {
                throw new ScenarioFileException(script.absentWhere(id) + ": 'absent " + id + "' names nobody in the"
                        + " user database");
            }
        }
        planner.setAbsent(script.absent());
    }

    /** Whom arrive, leave and cancel-by lines name must be known: said before the run, with file and line. */
    private static void checkPeople(ScenarioScript script, Setting setting, Attendance attendance) {
        String db = setting.name().equals("office") ? "person database" : "user database";
        for (ScenarioAction a : script.actions()) {
            boolean moves = a.verb().equals("arrive") || a.verb().equals("leave");
            if (moves && !attendance.knows(a.args().get(0))) {
                throw new ScenarioFileException(a.where() + ": '" + a.verb() + " " + kbh.util.Printable.inLine(
                        a.args().get(0)) + "' names nobody in the " + db);
            }
            if (a.verb().equals("cancel") && a.args().size() == 3 && !setting.people().containsKey(a.args().get(2))) {
                throw new ScenarioFileException(a.where() + ": 'by " + kbh.util.Printable.inLine(a.args().get(2))
                        + "' names nobody who may use the HRI Panel; people are "
                        + String.join(", ", setting.people().keySet()));
            }
        }
    }

    /** @return the secretary's objects (the objects file at 00:00:00, then the object lines) as request forms */
    private static List<SecretaryDesk.Entered> objects(ScenarioScript script, OfficeSetting office) {
        List<SecretaryDesk.Entered> objects = new ArrayList<>();
        if (script.objects() != null) {
            for (DeliveryObject o : DeliveryObject.read(script.objects())) {
                if (o.id() == 0) {
                    throw new ScenarioFileException(script.objects() + ": object id 0: the scenario's objects are"
                            + " numbered from 1 (an id 0 would take another object's id)");
                }
                objects.add(entered(0, o, office));
            }
        }
        for (ScenarioAction a : script.actions()) {
            if (a.verb().equals("object")) {
                objects.add(entered(a.millis(), OfficeObjects.parse(a), office));
            }
        }
        Set<Long> ids = new HashSet<>();
        for (SecretaryDesk.Entered e : objects) {
            if (!ids.add(e.form().id())) {
                throw new ScenarioFileException(script.file() + ": object id " + e.form().id()
                        + " is given twice; every object needs its own id");
            }
        }
        return objects;
    }

    private static SecretaryDesk.Entered entered(long millis, DeliveryObject o, OfficeSetting office) {
        String secretary = office.requesters().isEmpty() ? "secretary" : office.requesters().get(0);
        return new SecretaryDesk.Entered(millis, new RequestForm(o.id(), secretary, office.services().get(0),
                o.receiver(), null, null, new Request.Item(o.category(), o.confidential(), o.urgent())));
    }
}
