package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.memory.MemoryManager;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A fleet policy that raises an error refuses each request with its reason; no robot moves, nothing hangs. */
class FleetPolicyFailureTest {
    @Test
    void aBrokenFleetPolicyRefusesEachRequestWithItsReason(@TempDir Path dir) throws Exception {
        Path overlay = dir.resolve("broken-fleet");
        Files.createDirectories(overlay);
        Files.writeString(overlay.resolve("kbh_folder.P"), "base('" + KbhHome.policyBase("hospital") + "').\n");
        Files.writeString(overlay.resolve("fleet_policy.P"), ":- export assignment/4, under_way_when_stopped/2,"
                + " decision_words/2.\nassignment(_, _, _, _) :- X is foo + 1, X > 0.\n"
                + "under_way_when_stopped(_, stay).\ndecision_words(_, \"x\").\n");
        KBPlanner kb = new KBPlanner(overlay, KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioScript script = ScenarioScript.read(KbhHome.worlds().resolve("scenarios/hospital-fleet.scenario"));
        ScenarioResult r;
        try (MemoryManager memory = MemoryManager.empty()) {
            r = FleetScenarioRunner.run(script, kb, KbhHome.worlds().resolve("hospital-fleet.world"), memory);
        }
        String table = ScenarioText.table(r);
        assertTrue(r.refused(), table);
        long refusals = r.report().stream().filter(l -> l.contains("refused (the fleet policy did not answer:")
                && l.contains("type_error(evaluable")).count();
        assertEquals(7, refusals, table);
        assertTrue(r.events().stream().noneMatch(e -> e.kind().word().equals("service_started")), table);
    }
}
