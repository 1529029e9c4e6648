package kbh.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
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
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code kbh plan}: asks the KB Planner for a plan without moving the robot. */
@Command(name = "plan", mixinStandardHelpOptions = true,
        description = "Ask the KB Planner for a service plan (no robot moves).",
        subcommands = {PlanCommand.Office.class, PlanCommand.Hospital.class})
public final class PlanCommand {

    /** {@code kbh plan office}: the object-delivery plan of section 5.2. */
    @Command(name = "office", mixinStandardHelpOptions = true,
            description = "Plan an office object delivery: confidential, urgent by seniority, regular by distance.")
    static final class Office implements Callable<Integer> {
        @Spec
        CommandSpec spec;
        @Mixin
        KbOptions kbOptions;
        @Option(names = "--objects", paramLabel = "FILE",
                description = "Objects to deliver: object/5 facts or CSV id,category,receiver,confidential,urgent "
                        + "(default: the Policy-Base's object_facts.P).")
        Path objects;
        @Option(names = "--case", paramLabel = "CASE",
                description = "One of the thesis's cases of section 5.2.4: 1a, 1b, 2, 3 (instead of --objects).")
        String thesisCase;
        @Option(names = "--persons", paramLabel = "FILE", description = "Person database: person/6 facts or CSV.")
        Path persons;
        @Option(names = "--rooms", paramLabel = "FILE", description = "Rooms: room/1 facts or CSV with column room.")
        Path rooms;
        @Option(names = "--json", description = "Print one JSON object.")
        boolean json;

        @Override
        public Integer call() {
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
            OfficePlanner planner = new OfficePlanner(kbOptions.load("office"));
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
    }

    /** {@code kbh plan hospital}: the patient-care schedule of section 5.3. */
    @Command(name = "hospital", mixinStandardHelpOptions = true,
            description = "Plan hospital service requests by the user priority policy.")
    static final class Hospital implements Callable<Integer> {
        @Spec
        CommandSpec spec;
        @Mixin
        KbOptions kbOptions;
        @Option(names = "--requests", paramLabel = "FILE",
                description = "Service requests: service_request/6 facts or CSV "
                        + "id,service,requested_by,requested_for,from,to (default: the Policy-Base's).")
        Path requests;
        @Option(names = "--users", paramLabel = "FILE", description = "User database: user/5 facts or CSV.")
        Path users;
        @Option(names = "--json", description = "Print one JSON object.")
        boolean json;

        @Override
        public Integer call() {
            PrintWriter out = spec.commandLine().getOut();
            List<ServiceRequest> reqs = requests == null ? null : ServiceRequest.read(requests);
            List<HospitalUser> userList = users == null ? null : HospitalUser.read(users);
            HospitalPlanner planner = new HospitalPlanner(kbOptions.load("hospital"));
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
}
