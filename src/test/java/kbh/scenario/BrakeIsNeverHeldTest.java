package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
 * The emergency brake is the one command the door does not put to the Policy-Base: asking it would hold the
 * brake behind planning on the one Prolog thread. An access policy that refuses every brake does not stop one;
 * and "by hand" in a brake's reason is a reason, not a user.
 */
class BrakeIsNeverHeldTest {
    @Test
    void aBrakeBrakesWhateverTheAccessPolicySays(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "access_policy.P", "rule(unknown_user, User, _, deny) :-",
                "rule(nobody_brakes, _, brake, deny).\nrule(unknown_user, User, _, deny) :-");
        Path world = KbhHome.worlds().resolve("hospital.world");
        Path file = Files.writeString(dir.resolve("brake.scenario"), "scenario hospital\nworld " + world + "\nkb " + kb
                + "\nat 1 request n01 deliverMedicine p02 nursesRoom femaleWard\nat 2 start\nat 5 brake by hand\n"
                + "at 8 release\n");
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file), new KBPlanner(kb,
                KBPlanner.DEFAULT_TIME_LIMIT), world);
        Timeline.Event braked = r.events().stream().filter(e -> e.kind().word().equals("braked")).findFirst()
                .orElseThrow(() -> new AssertionError(ScenarioText.table(r)));
        assertEquals(5_000, braked.simMillis());
        assertTrue(braked.text().contains("by hand"), braked.text());
        assertTrue(r.report().get(0).endsWith("completed"), ScenarioText.table(r));
    }
}
