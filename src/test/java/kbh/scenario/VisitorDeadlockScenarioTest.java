package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 15, defect 4, as reported: after the Intensive Care Unit the robot heads for the Reception
 * Room just as the hospital's visitor comes out of it; the two used to wait for each other in the
 * doorway until the leg's 600 s limit failed the request.
 */
class VisitorDeadlockScenarioTest {
    @TempDir
    Path dir;

    @Test
    void theRobotAndTheVisitorInTheReceptionDoorwayBothGoOn() throws IOException, InterruptedException {
        Path file = dir.resolve("doorway.scenario");
        Files.writeString(file, String.join("\n",
                "scenario hospital",
                "world " + KbhHome.worlds().resolve("hospital.world").toAbsolutePath(),
                "at 31 request d01 guidePatient p02 doctorsRoom intensiveCareUnit",
                "at 31 start",
                "at 32 request d01 guidePatient p01 receptionRoom doctorsRoom",
                ""));
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file), kb, KbhHome.worlds().resolve("hospital.world"));
        String table = ScenarioText.table(r);

        assertTrue(r.completed(), table);
        assertFalse(r.refused(), table);
        assertEquals(2, r.report().size(), table);
        for (String line : r.report()) {
            assertTrue(line.endsWith("completed"), line);
        }
        // Nearly four minutes of work: the doorway costs the robot seconds, not the 600 s leg limit.
        List<Timeline.Event> ev = r.events();
        long end = ev.get(ev.size() - 1).simMillis();
        assertTrue(end < 6 * 60_000, "the run ended at " + end + " ms:\n" + table);
    }
}
