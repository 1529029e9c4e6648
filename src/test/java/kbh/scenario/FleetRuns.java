package kbh.scenario;

import java.nio.file.Path;
import kbh.memory.MemoryManager;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;

/** Runs a fleet's scenario on a bundled fleet world, with a memory of its own, for the fleet scenario tests. */
final class FleetRuns {
    private FleetRuns() {
    }

    static ScenarioResult run(Path scenario, KBPlanner kb, String world) throws InterruptedException {
        ScenarioScript script = ScenarioScript.read(scenario);
        try (MemoryManager memory = MemoryManager.empty()) {
            return FleetScenarioRunner.run(script, kb, KbhHome.worlds().resolve(world), memory);
        }
    }
}
