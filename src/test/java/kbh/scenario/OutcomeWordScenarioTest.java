package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.planner.KBPlanner;
import kbh.testing.PolicyBaseCopy;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * One outcome vocabulary, which a KBA extends by naming an existing mechanism: a hospital whose hand-over policy
 * answers its own word for an unconfirmed hand-over, and whose kbh_setting.P says that word means carry_on.
 */
class OutcomeWordScenarioTest {
    @Test
    void aKbaWordForTheFailureActionNamesAnExistingOutcome(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "handover_policy.P", "failure_(deliverObject, hand, give_up).",
                "failure_(deliverObject, hand, leave_it_at_the_bedside).");
        PolicyBaseCopy.edit(kb, "kbh_setting.P", "planning_contract(requests).",
                "planning_contract(requests).\noutcome_means(leave_it_at_the_bedside, carry_on).");
        Path world = KbhHome.worlds().resolve("hospital.world");
        Path file = Files.writeString(dir.resolve("bedside.scenario"), "scenario hospital\nworld " + world + "\nkb "
                + kb + "\nhandovers confirmed\nat 00:00:35 request n01 deliverMedicine p02 nursesRoom femaleWard\n"
                + "at 00:00:37 schedule\nat 00:00:40 start\nat 00:01:00 received 1\n");
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file), new KBPlanner(kb,
                KBPlanner.DEFAULT_TIME_LIMIT), world);
        Timeline.Event failed = r.events().stream().filter(e -> e.kind().word().equals("handover_failed")).findFirst()
                .orElseThrow(() -> new AssertionError(ScenarioText.table(r)));
        assertTrue(failed.text().contains("policy says leave_it_at_the_bedside"), failed.text());
        assertTrue(r.report().get(0).endsWith("completed"), "carry_on: the task counts as done\n"
                + ScenarioText.table(r));
    }
}
