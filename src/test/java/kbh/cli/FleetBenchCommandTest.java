package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import kbh.bench.FleetBenchmark;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** kbh bench fleet on a small shift: three rules on one and two robots, each a real fleet run. */
class FleetBenchCommandTest {
    @Test
    void oneRobotServesTheSameUnderEveryRuleAndTwoServeTheWholeShift(@TempDir Path dir) throws Exception {
        FleetBenchmark.Shift shift = new FleetBenchmark.Shift(8, 0.1, 3);
        List<FleetBenchmark.Row> rows = FleetBenchCommand.run(shift, List.of(1, 2), dir, r -> { });
        assertEquals(6, rows.size());
        assertEquals(List.of("fleet policy", "cost only", "round robin", "fleet policy", "cost only", "round robin"),
                rows.stream().map(FleetBenchmark.Row::rule).toList());
        FleetBenchmark.Row alone = rows.get(0);
        assertEquals(8, alone.completed(), alone.toString());
        for (FleetBenchmark.Row r : rows.subList(1, 3)) {
            // With one robot there is nothing to assign: every rule gives the same shift.
            assertEquals(alone.completed(), r.completed());
            assertEquals(alone.perHour(), r.perHour(), 1e-9);
            alone.waitSeconds().forEach((c, w) -> assertArrayEquals(w, r.waitSeconds().get(c), 1e-9, c));
        }
        for (FleetBenchmark.Row r : rows.subList(3, 6)) {
            assertEquals(8, r.completed(), r.rule() + " on 2 robots");
            assertTrue(r.decisionMedianMs() > 0 && r.decisionP95Ms() >= r.decisionMedianMs(), r.toString());
        }
    }

    /**
     * A fleet of one robot answers as the lone robot does (one Policy-Base, one answer): the same requests are
     * completed and the same are refused (the access policy's quota counts over the fleet as at one robot's door).
     */
    @Test
    void aFleetOfOneServesAndRefusesAsTheLoneRobotDoes(@TempDir Path dir) throws Exception {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        Path scenario = dir.resolve("shift.scenario");
        java.nio.file.Files.writeString(scenario, FleetBenchmark.shiftScenario(kb, new FleetBenchmark.Shift(40, 0.1, 5)));
        Path world = dir.resolve("one.world");
        java.nio.file.Files.writeString(world, FleetBenchmark.fleetWorld(1));
        kbh.scenario.ScenarioResult lone = kbh.scenario.ScenarioRunner.run(kbh.scenario.ScenarioScript.read(scenario),
                kb, world);
        kbh.scenario.ScenarioResult fleet;
        try (kbh.memory.MemoryManager memory = kbh.memory.MemoryManager.empty()) {
            fleet = kbh.scenario.FleetScenarioRunner.run(kbh.scenario.ScenarioScript.read(scenario), kb, world, memory);
        }
        long loneRefused = lone.report().stream().filter(l -> l.contains("): refused (")).count();
        long fleetRefused = fleet.report().stream().filter(l -> l.contains("): refused (")).count();
        assertTrue(loneRefused > 0, "the shift runs into the quota: " + lone.report());
        assertEquals(loneRefused, fleetRefused, fleet.report().toString());
        assertEquals(lone.report().stream().filter(l -> l.endsWith("): completed")).map(l -> l.replaceFirst("^r1: ", ""))
                .toList(), fleet.report().stream().filter(l -> l.endsWith("): completed"))
                .map(l -> l.replaceFirst("^r1: ", "")).toList());
    }

    @Test
    void theShiftIsTheSameForTheSameSeedAndAsksOnlyWhatEachUserMay() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        String a = FleetBenchmark.shiftScenario(kb, new FleetBenchmark.Shift(40, 1, 7));
        assertEquals(a, FleetBenchmark.shiftScenario(kb, new FleetBenchmark.Shift(40, 1, 7)));
        assertTrue(!a.equals(FleetBenchmark.shiftScenario(kb, new FleetBenchmark.Shift(40, 1, 8))));
        List<String> lines = a.lines().filter(l -> l.contains(" request ")).toList();
        assertEquals(40, lines.size());
        for (String l : lines) {
            String[] w = l.split(" ");
            assertTrue(new kbh.planner.hospital.HospitalPlanner(kb).mayRequest(w[3]).contains(w[4]), l);
        }
    }
}
