package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The office with a fleet of two robots (office-fleet.scenario): a start sends the secretary's desk to the fleet,
 * whose policy (office/fleet_policy.P) puts confidential mail in r1's locked drawer and one robot to a room; each
 * robot plans its round by the office's policies; what a robot carries stays with it; the run repeats.
 */
class OfficeFleetScenarioTest {
    private static final KBPlanner KB = new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT);

    private static ScenarioResult run(Path scenario) throws InterruptedException {
        return FleetRuns.run(scenario, KB, "office-fleet.world");
    }

    private static List<String> lines(ScenarioResult r) {
        return r.events().stream().map(Timeline.Event::text).toList();
    }

    @Test
    void theDeskGoesOutOnTwoRobotsByTheFleetPolicyAndTheRunRepeats() throws InterruptedException {
        ScenarioResult first = run(KbhHome.worlds().resolve("scenarios/office-fleet.scenario"));
        String table = ScenarioText.table(first);
        assertTrue(first.completed(), table);
        assertEquals(List.of("r1", "r2"), first.robots());
        // Confidential mail in r1's locked drawer; Kim's mail goes with Lee's letter (Room 8408); Room 8410 on r2.
        for (String delivered : List.of("r1: object 3 (Mail for lee, confidential): delivered",
                "r1: object 1 (Mail for kim, regular): delivered", "r2: object 4 (Fax for smith, urgent): delivered",
                "r2: object 2 (Report for park, regular): delivered", "r1: object 5 (Notes for ali, urgent): delivered",
                "r1: object 6 (Mail for ali, confidential): delivered")) {
            assertTrue(first.report().contains(delivered), delivered + " in\n" + table);
        }
        List<String> said = lines(first);
        assertTrue(said.contains("Fleet: object 3 went to r1: r2 has no locked drawer; r1 reaches the receiver's room"
                + " in about 28 s"), table);
        assertTrue(said.contains("Fleet: object 1 went to r1: r1 goes to Room 8408 already, r2 does not; r1 reaches"
                + " the receiver's room in about 28 s"), table);
        // Each robot's round by the office's own policies: the confidential hand-over to Lee is made alone.
        assertTrue(said.contains("r1: Service plan generated: visits Room 8408 (lee), Room 8408 (kim); persons [lee,"
                + " kim], locations [8408]"), table);
        // r2 braked out on its round: what it carries is loaded on it and stays.
        assertTrue(said.contains("Fleet: request 2 stays with r2 until it is released: it is under way, and the fleet"
                + " policy keeps a deliverObject under way with its robot (under_way_when_stopped/2)"), table);
        // With r1 braked, the confidential letter for Ali waits for a locked drawer, and goes to r1 at its release.
        assertTrue(said.contains("Fleet: no robot may take object 6 now: r1 is stopped (braked: battery low); r2 has no"
                + " locked drawer"), table);
        assertTrue(said.contains("Fleet: object 6 went to r1: r2 has no locked drawer; r1 reaches the receiver's room"
                + " in about 27 s"), table);
        assertEquals(first.events(), run(KbhHome.worlds().resolve("scenarios/office-fleet.scenario")).events());
    }

    /**
     * A start while a robot is out on a round sends what the desk holds with a robot at the desk, even to the room the
     * robot out goes to (it would take it only at its next start).
     */
    @Test
    void aRobotAtTheDeskTakesWhatASecondStartSends(@TempDir Path dir) throws Exception {
        Path s = dir.resolve("second-start.scenario");
        Files.writeString(s, "scenario office\nat 00:00:02 object 1 Mail lee 1 0\nat 00:00:05 start\n"
                + "at 00:00:10 object 2 Report kim 0 0\nat 00:00:12 start\n");
        ScenarioResult r = run(s);
        String table = ScenarioText.table(r);
        assertTrue(r.completed(), table);
        assertTrue(lines(r).contains("Fleet: object 2 went to r2: r1 is out on a round; r2 reaches the receiver's room"
                + " in about 28 s"), table);
        assertTrue(r.report().contains("r2: object 2 (Report for kim, regular): delivered"), table);
    }

    /**
     * As at one robot's start: an object the Policy-Base refuses refuses the whole request and no robot moves; the
     * object taken waits with its robot and goes out at the next start (nothing the desk sent is lost).
     */
    @Test
    void anObjectThePolicyBaseRefusesKeepsEveryRobotAtTheDesk(@TempDir Path dir) throws Exception {
        Path s = dir.resolve("refused.scenario");
        Files.writeString(s, "scenario office\nat 00:00:02 object 1 Mail kim 0 0\nat 00:00:02 object 2 Letter park 0 0\n"
                + "at 00:00:05 start\nat 00:00:30 start\n");
        ScenarioResult r = run(s);
        String table = ScenarioText.table(r);
        List<String> said = lines(r);
        assertTrue(said.contains("Request refused before the robot moves: the request holds object 2 (Letter for park),"
                + " which the Policy-Base refuses; no robot moved"), table);
        assertFalse(r.events().stream().anyMatch(e -> e.simMillis() < 30_000 && e.text().contains("Going to")), table);
        assertTrue(r.report().contains("r1: object 1 (Mail for kim, regular): delivered"), table);
    }
}
