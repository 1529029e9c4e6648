package kbh.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import kbh.planner.KBPlanner;
import kbh.planner.SettingFolder;
import kbh.planner.FactsTable;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Type;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.util.JsonOutput;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code kbh plan [SETTING]}: asks the KB Planner for a plan without moving the robot. The setting is a folder:
 * its kbh_setting.P's planning contract says whether it plans objects (the office's delivery plan of section 5.2)
 * or requests (the hospital's schedule of section 5.3).
 */
@Command(name = "plan", mixinStandardHelpOptions = true,
        description = "Ask the KB Planner for a service plan (no robot moves).")
public final class PlanCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;
    @Mixin
    KbOptions kbOptions;
    @Parameters(index = "0", arity = "0..1", paramLabel = "SETTING",
            description = "A bundled setting: a folder of src/main/prolog/ with a kbh_setting.P (hospital, office,"
                + " ...; default: --kb's folder, else hospital).")
    String setting;

    @Option(names = "--objects", paramLabel = "FILE",
            description = "A setting of objects: the objects to deliver, object/5 facts or CSV"
                    + " id,category,receiver,confidential,urgent (default: the Policy-Base's object_facts.P).")
    Path objects;
    @Option(names = "--case", paramLabel = "CASE",
            description = "The office: one of the thesis's cases of section 5.2.4: 1a, 1b, 2, 3 (instead of --objects).")
    String thesisCase;
    @Option(names = "--persons", paramLabel = "FILE", description = "A setting of objects: person/6 facts or CSV.")
    Path persons;
    @Option(names = "--rooms", paramLabel = "FILE", description = "A setting of objects: room/1 facts or CSV with"
            + " column room.")
    Path rooms;
    @Option(names = "--requests", paramLabel = "FILE",
            description = "A setting of requests: service_request/6 facts or CSV "
                    + "id,service,requested_by,requested_for,from,to (default: the Policy-Base's).")
    Path requests;
    @Option(names = "--users", paramLabel = "FILE", description = "A setting of requests: user/5 facts or CSV.")
    Path users;
    @Option(names = "--json", description = "Print one JSON object.")
    boolean json;

    @Override
    public Integer call() {
        SettingFolder folder = folder();
        boolean objectsContract = folder.contract() == SettingFolder.Contract.OBJECTS;
        String wrong = objectsContract ? (requests != null ? "--requests" : users != null ? "--users" : null)
                : (objects != null ? "--objects" : thesisCase != null ? "--case" : persons != null ? "--persons"
                        : rooms != null ? "--rooms" : null);
        if (wrong != null) {
            throw new IllegalArgumentException(wrong + " is not for " + folder.name() + ", whose Policy-Base plans "
                    + folder.contract().word() + " (" + SettingFolder.FILE + ")");
        }
        KBPlanner kb = kbOptions.load(folder.dir());
        return objectsContract ? planObjects(kb) : planRequests(kb);
    }

    private SettingFolder folder() {
        if (kbOptions.kb != null && setting == null) {
            return SettingFolder.read(kbOptions.kb);
        }
        String name = setting == null ? SettingFolder.DEFAULT : setting;
        SettingFolder bundled = SettingFolder.bundled(name);
        if (bundled == null) {
            throw new IllegalArgumentException("unknown setting '" + kbh.util.Printable.inLine(name) + "': say one of "
                    + String.join(", ", SettingFolder.bundledNames()) + ", or --kb DIR");
        }
        return kbOptions.kb != null ? SettingFolder.read(kbOptions.kb) : bundled;
    }

    /** The object-delivery plan: confidential, urgent by seniority, regular by distance (section 5.2). */
    private int planObjects(KBPlanner kb) {
        PrintWriter out = spec.commandLine().getOut();
        Path objectsFile = objects;
        if (thesisCase != null) {
            if (objects != null) {
                throw new IllegalArgumentException("give either --case or --objects, not both");
            }
            objectsFile = OfficeCases.file(thesisCase);
        }
        List<DeliveryObject> objs = objectsFile == null ? null : DeliveryObject.read(objectsFile);
        List<Person> people = persons == null ? null : Person.read(persons);
        List<Long> roomList = rooms == null ? null
                : FactsTable.read(rooms, "room", List.of(new Column("room", Type.INT))).stream()
                        .map(r -> r.number(0)).toList();
        OfficePlanner planner = new OfficePlanner(kb);
        if (people != null) {
            planner.setPersons(people);
        }
        if (roomList != null) {
            planner.setRooms(roomList);
        }
        if (objs != null) {
            planner.setObjects(objs);
        } else {
            planner.adoptBundledObjects();
        }
        DeliveryPlan plan = planner.plan();
        out.println(json ? JsonOutput.line(plan) : plan.thesisText());
        out.flush();
        return plan.valid() ? ExitCodes.OK : ExitCodes.REJECTED;
    }

    /** The schedule of requests by the user priority policy (section 5.3). */
    private int planRequests(KBPlanner kb) {
        PrintWriter out = spec.commandLine().getOut();
        List<ServiceRequest> reqs = requests == null ? null : ServiceRequest.read(requests);
        List<HospitalUser> userList = users == null ? null : HospitalUser.read(users);
        HospitalPlanner planner = new HospitalPlanner(kb);
        if (userList != null) {
            planner.setUsers(userList);
        }
        if (reqs != null) {
            planner.setRequests(reqs);
        } else {
            planner.adoptBundledRequests();
        }
        ServicePlan plan = planner.plan();
        if (json) {
            out.println(JsonOutput.line(plan));
        } else {
            out.print(HospitalPlanText.of(planner, plan));
        }
        out.flush();
        // Like an empty office request, nothing to schedule is no plan.
        return plan.refused().isEmpty() && !plan.requests().isEmpty() ? ExitCodes.OK : ExitCodes.REJECTED;
    }
}
