package kbh.scenario;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.setting.PolicySetting;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.Setting;
import kbh.world.WorldModel;

/**
 * What a scenario run is given before the supervisor's threads start: its setting with the people as the
 * scenario has them (a persons file, who is absent), how its attendance lines reach the Policy-Base, and the
 * secretary's desk of objects. Whom a line names is checked here, so a mistake is said with its file and line
 * before the robot moves.
 *
 * @param setting the setting plug-in, on the scenario's Policy-Base
 * @param attendance how arrive and leave change the Policy-Base's attendance facts
 * @param desk the office's objects by the time they are entered (empty in the hospital)
 */
record ScenarioCast(Setting setting, Attendance attendance, SecretaryDesk desk) {
    /** @throws ScenarioFileException naming file and line of a line that names nobody, or a bad objects file */
    static ScenarioCast of(ScenarioScript script, KBPlanner kb, WorldModel world) {
        Setting setting;
        Attendance attendance;
        SecretaryDesk desk;
        if (script.contract() == kbh.planner.SettingFolder.Contract.OBJECTS) {
            OfficePlanner planner = officePlanner(script, kb);
            PolicySetting office = new PolicySetting(kb, world);
            setting = office;
            attendance = Attendance.office(planner);
            desk = new SecretaryDesk(objects(script, office));
        } else {
            HospitalPlanner planner = new HospitalPlanner(kb);
            setting = new PolicySetting(kb, world);
            attendance = Attendance.hospital(planner, setting::describeUser);
            hospitalAttendance(script, planner, attendance);
            desk = new SecretaryDesk(List.of());
        }
        checkPeople(script, setting, attendance);
        return new ScenarioCast(setting, attendance, desk);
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
        String db = script.contract() == kbh.planner.SettingFolder.Contract.OBJECTS ? "person database"
                : "user database";
        for (ScenarioAction a : script.actions()) {
            boolean moves = a.verb().equals("arrive") || a.verb().equals("leave");
            if (moves && !attendance.knows(a.args().get(0))) {
                throw new ScenarioFileException(a.where() + ": '" + a.verb() + " " + kbh.util.Printable.inLine(
                        a.args().get(0)) + "' names nobody in the " + db);
            }
            // Who a 'by USER' names (cancel 3 by p02, start by p02) must be someone of the setting's people.
            String by = a.verb().equals("cancel") && a.args().size() == 3 ? a.args().get(2)
                    : ScenarioScript.BY_USER.contains(a.verb()) && a.args().size() == 2 ? a.args().get(1) : null;
            if (by != null && !setting.people().containsKey(by)) {
                throw new ScenarioFileException(a.where() + ": 'by " + kbh.util.Printable.inLine(by)
                        + "' names nobody who may use the HRI Panel; people are "
                        + String.join(", ", setting.people().keySet()));
            }
        }
    }

    /** @return the secretary's objects (the objects file at 00:00:00, then the object lines) as request forms */
    private static List<SecretaryDesk.Entered> objects(ScenarioScript script, PolicySetting office) {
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

    private static SecretaryDesk.Entered entered(long millis, DeliveryObject o, PolicySetting office) {
        String secretary = office.requesters().isEmpty() ? "secretary" : office.requesters().get(0);
        return new SecretaryDesk.Entered(millis, new RequestForm(o.id(), secretary, office.services().get(0),
                o.receiver(), null, null, new Request.Item(o.category(), o.confidential(), o.urgent())));
    }
}
