package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import kbh.util.KbhHome;
import kbh.planner.PolicyFiles;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * The recipe of src/main/prolog/README.md "Adding a service", as shipped in
 * examples/hospital-linen: a knowledge-base administrator's overlay of the
 * hospital Policy-Base with one more service, fetchLinen (is-a deliverObject),
 * works in plan, scenario and console with no rebuild. One Policy-Base per
 * JVM: every test of this class uses the example folder.
 */
class AddedServiceExampleTest {
    private static final Path EXAMPLE = KbhHome.get().resolve("src/main/prolog/examples/hospital-linen");

    @Test
    void theExampleIsAnOverlayOfTheHospitalThatReplacesOnlyItsTaskProcedureBase() {
        Path hospital = KbhHome.policyBase("hospital");
        List<String> own = new ArrayList<>();
        for (Path f : PolicyFiles.modules(EXAMPLE)) {
            if (!f.getParent().equals(hospital)) {
                own.add(EXAMPLE.relativize(f).toString());
            }
        }
        assertEquals(List.of("task_procedure_base.P"), own, "the example's own modules, the rest the hospital's");
        assertEquals(PolicyFiles.modules(hospital).size(), PolicyFiles.modules(EXAMPLE).size());
    }

    @Test
    void planOrdersTheNewServiceAndGivesItsLocationIds() {
        CliRunner r = CliRunner.run("plan", "hospital", "--kb", EXAMPLE.toString(), "--requests",
                KbhHome.get().resolve("src/main/prolog/cases/hospital_linen_requests.P").toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("request 1 (fetchLinen by n01 for n01): move from < supportRoom > to < femaleWard >"),
                r.out());
        assertTrue(r.out().contains("Locations: [103,109,101,109]"), r.out());
    }

    @Test
    void aScenarioRunsTheNewServiceAsADeliverObjectAndThePolicyBaseRefusesAPatient() {
        CliRunner r = CliRunner.run("scenario", "--scenario",
                KbhHome.worlds().resolve("scenarios/hospital-linen.scenario").toString());
        assertEquals(1, r.code(), "a refused request makes the run exit 1 (README, Exit codes): " + r.err());
        assertTrue(r.out().contains("Execution of nurse A. Mim's request 1 (service #1, fetch linen) started"), r.out());
        assertTrue(r.out().contains("Target location #1 is Support Room (103): take the linen from n01"), r.out());
        assertTrue(r.out().contains("At femaleWard: hand the linen to n01"), r.out());
        // Refused at the door by the access policy, before it gets an id: the nurse's next request is request 2.
        assertTrue(r.out().contains("p02 may not request fetchLinen for p02: only a doctor or nurse may request"
                + " fetchLinen (rule access_policy:category_may_request)"), r.out());
        assertTrue(r.out().contains("request 2 (nurse A. Mim: deliverMedicine for p02, nursesRoom -> femaleWard):"
                + " completed"), r.out());
    }

    @Test
    void theConsoleOffersTheNewServiceByItsWord() {
        String script = "login n01\nrequest linen n01 supportRoom femaleWard\nschedule\nstart\nwait\nquit\n";
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new ConsoleCommand(new ByteArrayInputStream(script.getBytes(StandardCharsets.UTF_8)),
                out)).execute("--kb", EXAMPLE.toString(), "--speed", "1000");
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertEquals(0, code, text);
        assertTrue(text.contains("request 1 accepted: fetchLinen for n01 from supportRoom to femaleWard"), text);
        assertTrue(text.contains("Service #1 completed"), text);
    }
}
