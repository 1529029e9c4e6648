package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The office's hand-over with "handovers confirmed" (issue 14, item 4): the robot waits in the receiver's room for
 * the time office/handover_policy.P gives; a receiver who confirms is served, one who does not fails the delivery,
 * and the thesis's failure_action/3 says what follows.
 */
class OfficeHandOverScenarioTest {
    @TempDir
    Path dir;

    @Test
    void theOfficeWaitsForTheReceiverAndAppliesFailureActionWithoutAConfirmation() throws Exception {
        // Case 2: the robot reaches Room 8406 (ali) at 00:00:29 and Room 8408 (lee, kim) at 00:02:32 when ali's
        // hand-over is confirmed at once (measured); lee confirms, kim does not.
        String text = "scenario office\nworld " + KbhHome.worlds().resolve("office.world") + "\nobjects "
                + KbhHome.policyBase("office").resolve("../cases/office_case2.P").normalize()
                + "\nhandovers confirmed\nat 00:00:05 start\nat 00:00:40 received 2\nat 00:01:20 received 3\n";
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(Files.writeString(dir.resolve("t.scenario"), text)),
                new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT),
                KbhHome.worlds().resolve("office.world"));
        assertTrue(r.events().stream().anyMatch(e -> e.kind().word().equals("delivered") && e.requestId() == 2),
                ScenarioText.table(r));
        assertTrue(r.events().stream().anyMatch(e -> e.kind().word().equals("delivered") && e.requestId() == 3),
                ScenarioText.table(r));
        Timeline.Event kim = r.events().stream().filter(e -> e.kind().word().equals("not_delivered") && e.requestId() == 1)
                .findFirst().orElseThrow(() -> new AssertionError(ScenarioText.table(r)));
        assertTrue(kim.text().contains("kim did not confirm the hand-over in time; policy says retry_after_remaining"),
                kim.text());
    }

}
