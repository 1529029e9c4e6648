package kbh.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import kbh.planner.ExplanationStep;
import kbh.planner.KBPlanner;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.planner.SettingFolder;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.planner.office.Visit;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code kbh diff-planner --kb DIR} (hidden): one side of {@code kbh diff}. SWI-Prolog holds one Policy-Base per
 * process and folders share module names, so each folder is planned in a child of its own, through the planners
 * KBH plans with (what diff says is what the robot would do). It writes what the folder knows, then reads cases
 * from standard input and writes one answer per case, each a JSON line ({@link DiffMessages}).
 */
@Command(name = "diff-planner", hidden = true,
        description = "Plan kbh diff's cases under one folder (kbh diff starts it; not for people).")
public final class DiffPlannerCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;
    @Option(names = "--kb", paramLabel = "DIR", required = true, description = "The Policy-Base folder.")
    Path kb;
    @Option(names = "--time-limit", paramLabel = "MS", required = true,
            description = "Time limit of one planning query in milliseconds.")
    long timeLimitMs;

    @Override
    public Integer call() throws IOException {
        SettingFolder folder = SettingFolder.read(kb);
        KBPlanner planner = new KBPlanner(folder.dir(), Duration.ofMillis(timeLimitMs));
        Side side = folder.contract() == SettingFolder.Contract.OBJECTS ? new OfficeSide(new OfficePlanner(planner))
                : new HospitalSide(new HospitalPlanner(planner));
        PrintWriter out = spec.commandLine().getOut();
        out.println(DiffMessages.write(side.knowledge()));
        out.flush();
        BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
        for (String line; (line = in.readLine()) != null; ) {
            DiffMessages.Case c = DiffMessages.read(line, DiffMessages.Case.class);
            DiffMessages.Answer a;
            try {
                a = side.plan(c);
            } catch (PlannerTimeoutException | PolicyException e) {
                // The parent ends the diff with this reason: a folder that cannot plan a case is no answer.
                a = DiffMessages.Answer.failed(kbh.util.Failures.describe(e));
            }
            out.println(DiffMessages.write(a));
            out.flush();
        }
        return ExitCodes.OK;
    }

    /** One planning contract's questions: what the folder knows, and its plan of a case. */
    private interface Side {
        DiffMessages.Knowledge knowledge();

        DiffMessages.Answer plan(DiffMessages.Case c);
    }

    /** A folder of requests (the hospital's contract). */
    private record HospitalSide(HospitalPlanner planner) implements Side {
        @Override
        public DiffMessages.Knowledge knowledge() {
            return new DiffMessages.Knowledge(planner.users().stream().map(u -> u.id()).toList(),
                    planner.taskProcedures().services(), planner.locations(), List.of());
        }

        @Override
        public DiffMessages.Answer plan(DiffMessages.Case c) {
            planner.setRequests(c.requests());
            ServicePlan plan = planner.plan();
            Map<String, String> refused = new LinkedHashMap<>();
            for (String r : plan.refused()) {
                int colon = r.indexOf(": "); // HospitalPlanner.plan writes "id: reason"
                refused.put(r.substring(0, colon), r.substring(colon + 2));
            }
            List<String> visits = new ArrayList<>();
            if (plan.locations().size() == 2 * plan.requests().size()) {
                // Each planned request's From and To ids, by request id: a change of place, not of order.
                Map<Long, String> places = new java.util.TreeMap<>();
                for (int i = 0; i < plan.requests().size(); i++) {
                    places.put(plan.requests().get(i), plan.locations().get(2 * i) + "->"
                            + plan.locations().get(2 * i + 1));
                }
                places.forEach((id, leg) -> visits.add(id + ": " + leg));
            } else {
                // A service_plan/1 not of two locations a request: compared as it is.
                visits.add("locations " + plan.locations());
            }
            return new DiffMessages.Answer(plan.requests().stream().map(String::valueOf).toList(), refused, visits,
                    planner.explanation().stream().map(ExplanationStep::text).toList(), null);
        }
    }

    /** A folder of objects (the office's contract). */
    private record OfficeSide(OfficePlanner planner) implements Side {
        @Override
        public DiffMessages.Knowledge knowledge() {
            return new DiffMessages.Knowledge(planner.persons().stream().map(Person::id).toList(), List.of(),
                    List.of(), planner.taskProcedures().categories());
        }

        @Override
        public DiffMessages.Answer plan(DiffMessages.Case c) {
            planner.setObjects(c.objects());
            DeliveryPlan plan = planner.plan();
            List<String> visits = new ArrayList<>();
            for (Visit v : plan.visits()) {
                visits.add("Room " + v.room() + " (" + String.join(", ", v.persons()) + ")");
            }
            return new DiffMessages.Answer(plan.persons(), plan.valid() ? Map.of() : Map.of("request", plan.reason()),
                    visits, planner.explain(), null);
        }
    }
}
