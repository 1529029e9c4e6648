package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.planner.KBPlanner;
import kbh.testing.PolicyBaseCopy;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The retry cap is knowledge: a KBA whose failure_action/3 always says retry_after_remaining sets how often the
 * robot tries (delivery_execution_policy:retry_limit/1), and the robot gives the object up after that many
 * attempts, saying so.
 */
class OfficeRetryLimitTest {
    @Test
    void anUrgentObjectForSomeoneAwayIsTriedAsOftenAsThePolicyBaseSays(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("office", dir);
        PolicyBaseCopy.edit(kb, "delivery_execution_policy.P",
                "failure_action_(urgent, 1, retry_after_remaining) :- !.",
                "failure_action_(urgent, _, retry_after_remaining) :- !.");
        PolicyBaseCopy.edit(kb, "delivery_execution_policy.P", "retry_limit(10).", "retry_limit(3).");
        Path world = KbhHome.worlds().resolve("office.world");
        Path file = dir.resolve("away.scenario");
        Files.writeString(file, "scenario office\nworld " + world + "\nkb " + kb + "\nabsent kim\n"
                + "at 1 object 1 Mail kim 0 1\nat 2 start\n");
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file), new KBPlanner(kb,
                KBPlanner.DEFAULT_TIME_LIMIT), world);
        String report = String.join("\n", r.report());
        assertTrue(report.contains("given up after 3 attempts, the Policy-Base's retry_limit/1"), report);
        long tries = r.events().stream().filter(e -> e.kind().word().equals("leg") && e.text().contains("8408")).count();
        assertEquals(3, tries, String.join("\n", r.events().stream().map(e -> e.clock() + " " + e.text()).toList()));
    }
}
