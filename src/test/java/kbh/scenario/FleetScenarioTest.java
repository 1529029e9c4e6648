package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import kbh.memory.MemoryManager;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The hospital with a fleet of two robots (hospital-fleet.scenario): the fleet policy names the robot of each
 * request, a robot that faults hands on what another may take, and the run is the same every time.
 */
class FleetScenarioTest {
    private static final KBPlanner KB = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);

    private static ScenarioResult run(Path scenario) throws InterruptedException {
        return FleetRuns.run(scenario, KB, "hospital-fleet.world");
    }

    private static ScenarioResult bundled() throws InterruptedException {
        return run(KbhHome.worlds().resolve("scenarios/hospital-fleet.scenario"));
    }

    /** @return for each request, the robot that completed it (each at most once) */
    private static Map<Long, String> servedBy(List<Timeline.Event> events) {
        Map<Long, String> out = new TreeMap<>();
        for (Timeline.Event e : events) {
            if (e.kind().word().equals("service_completed")) {
                String robot = e.text().substring(0, e.text().indexOf(':'));
                assertEquals(null, out.put(e.requestId(), robot), "request " + e.requestId() + " completed twice: "
                        + events);
            }
        }
        return out;
    }

    @Test
    void eachRequestGoesToTheRobotThePolicyNamesAndIsServedOnceAndTheRunRepeats() throws InterruptedException {
        ScenarioResult first = bundled();
        String table = ScenarioText.table(first);
        assertTrue(first.completed(), table);
        assertEquals(List.of("r1", "r2"), first.robots());
        // Medicine travels in r1's locked drawer: every medicine request went to r1, and the policy says why.
        for (Timeline.Event e : first.events()) {
            if (e.kind().word().equals("assigned") && e.text().contains("request 4 ")) {
                assertEquals("Fleet: request 4 went to r1: r2 has no locked drawer; r1 reaches the start in about 23 s",
                        e.text());
            }
        }
        long completed = first.report().stream().filter(l -> l.endsWith(": completed")).count();
        assertEquals(7, completed, table);
        Map<Long, String> served = servedBy(first.events());
        assertEquals(7, served.size(), table);
        assertEquals("r1", served.get(2L));
        assertEquals("r1", served.get(7L));
        assertTrue(served.containsValue("r2"), "both robots serve: " + served);
        // The same scenario, the same timeline.
        assertEquals(first.events(), bundled().events());
    }

    @Test
    void aRobotThatFaultsHandsOnWhatTheOtherMayTakeAndKeepsItsLockedMedicine() throws InterruptedException {
        ScenarioResult r = bundled();
        String table = ScenarioText.table(r);
        Map<Long, String> served = servedBy(r.events());
        // At 00:02:30 r1 faults holding request 4 (medicine, under way: it stays in the drawer), 6 and 1 (not begun).
        assertTrue(table.contains("00:02:30    Fleet: request 6 went to r2: r1 is stopped (a fault: drive motor"
                + " overheated)"), table);
        assertTrue(table.contains("00:02:30    r1: Request 6 cancelled by the fleet, which hands it to r2"), table);
        assertTrue(table.contains("00:02:30    Fleet: request 4 stays with r1 until it is released: it is under way,"
                + " and the fleet policy keeps a deliverMedicine under way with its robot (under_way_when_stopped/2)"),
                table);
        assertEquals("r2", served.get(6L));
        assertEquals("r2", served.get(1L));
        assertEquals("r1", served.get(4L), "the medicine under way is served by r1 after its release");
        assertTrue(r.report().contains("r2: request 6 (nurse A. Mim: guidePatient for p01, maleWard -> diagnosticLab):"
                + " completed"), r.report().toString());
    }

    /** @return a scenario file of these lines on hospital-fleet.world */
    private static Path fleetScenario(Path dir, String name, String lines) throws java.io.IOException {
        Path s = dir.resolve(name + ".scenario");
        Files.writeString(s, "scenario hospital\nworld " + KbhHome.worlds().resolve("hospital-fleet.world") + "\n"
                + lines);
        return s;
    }

    /**
     * One Policy-Base, one answer: the same request twice is refused by a lone robot's intake, and so by the fleet's,
     * also when round robin sends the second to the other robot, and also when it would wait for a robot.
     */
    @Test
    void theSameRequestTwiceIsRefusedWhicheverRobotOrNoneWouldTakeIt(@TempDir Path dir) throws Exception {
        Path s = fleetScenario(dir, "twice", "at 00:00:05 request n01 provideInfo p02 femaleWard maleWard\n"
                + "at 00:00:06 request n01 provideInfo p02 femaleWard maleWard\n"
                + "at 00:00:10 brake r1 checking the drawer\n"
                + "at 00:00:20 request n01 deliverMedicine p02 nursesRoom femaleWard\n"
                + "at 00:00:21 request n01 deliverMedicine p02 nursesRoom femaleWard\n"
                + "at 00:00:30 start\n");
        ScenarioScript script = ScenarioScript.read(s);
        ScenarioResult r;
        try (MemoryManager memory = MemoryManager.empty()) {
            r = FleetScenarioRunner.run(script, KB, KbhHome.worlds().resolve("hospital-fleet.world"), memory,
                    kbh.fleet.RoundRobinAssigner::new).result();
        }
        String table = ScenarioText.table(r);
        assertTrue(table.contains("r1: Service request 1 of nurse A. Mim received"), table);
        assertTrue(table.contains("r2: Request 2 refused: request 1, still outstanding, asks for this already"), table);
        // The medicine waits for r1 (braked); the same medicine again is refused at once, with the door's words.
        assertTrue(table.contains("Fleet: no robot may take request 3 now"), table);
        assertTrue(table.contains("Fleet: request 4 refused: request 3, still outstanding, asks for this already"),
                table);
    }

    @Test
    void aRequestNoRobotMayTakeWaitsAndGoesOutWhenTheRobotIsReleased(@TempDir Path dir) throws Exception {
        Path s = fleetScenario(dir, "waits", "at 00:00:05 start\n"
                + "at 00:00:10 brake r1 checking the drawer\n"
                + "at 00:00:20 request n01 deliverMedicine p02 nursesRoom femaleWard\n"
                + "at 00:00:30 release r1 drawer checked\n");
        ScenarioResult r = run(s);
        String table = ScenarioText.table(r);
        assertTrue(table.contains("00:00:20    Fleet: no robot may take request 1 now: r1 is stopped (braked: checking"
                + " the drawer); r2 has no locked drawer"), table);
        assertTrue(table.contains("00:00:30    Fleet: request 1 went to r1: r2 has no locked drawer"), table);
        assertEquals("r1", servedBy(r.events()).get(1L), table);
    }

    /**
     * Two requests to opposite ends of the hall, the second at every offset over a minute (every 7 s): where the
     * policy gives one to each robot (offsets up to 35 s) the robots meet head-on in the 2.5 m hall, and where it
     * gives both to r1 (which ends the first where the second begins) one robot drives. Each time both requests
     * are completed and every robot that served is back at its start: no standoff holds a robot.
     */
    @Test
    void robotsDrivingHeadOnPassEachOtherAtEveryOffset(@TempDir Path dir) throws Exception {
        for (int offset = 0; offset <= 63; offset += 7) {
            Path s = dir.resolve("head-on-" + offset + ".scenario");
            Files.writeString(s, "scenario hospital\ntime-limit 00:15:00\nat 00:00:01 start\n"
                    + "at 00:00:02 request d01 guidePatient p03 westCorridorLeft eastCorridorRight\n"
                    + "at " + kbh.util.Timeline.clock(2000 + offset * 1000L)
                    + " request d01 guidePatient p01 eastCorridorRight westCorridorLeft\n");
            ScenarioResult r = run(s);
            String table = ScenarioText.table(r);
            assertTrue(r.completed(), "offset " + offset + " s: " + table);
            Map<Long, String> served = servedBy(r.events());
            assertEquals(List.of(1L, 2L), List.copyOf(served.keySet()), "offset " + offset + " s: " + table);
            assertEquals(served.values().stream().distinct().count(), r.events().stream()
                    .filter(e -> e.kind().word().equals("back_at_start")).count(), "offset " + offset + " s: " + table);
            if (offset <= 35) {
                assertEquals(2, served.values().stream().distinct().count(), "offset " + offset + " s: " + table);
            }
        }
    }

    /** why says the fleet policy's words for each request held, then each robot's plan as its policies explain it. */
    @Test
    void whySaysWhoHoldsEachRequestAndWhyThenEachRobotsPlan(@TempDir Path dir) throws Exception {
        Path s = dir.resolve("why.scenario");
        Files.writeString(s, "scenario hospital\nat 00:00:35 request p02 provideInfo p03 femaleWard maleWard\n"
                + "at 00:00:35 request n01 deliverMedicine p02 nursesRoom femaleWard\nat 00:00:40 start\n"
                + "at 00:01:00 request d01 guidePatient p03 doctorsRoom vipCabin\nat 00:01:01 why\n");
        List<String> why = run(s).events().stream().filter(e -> e.kind().word().equals("why")).map(Timeline.Event::text)
                .toList();
        assertEquals(6, why.size(), why.toString());
        assertEquals("Why: request 3 went to r2: r1 would reach it in about 29 s; r2 reaches the start in about 13 s",
                why.get(2));
        assertTrue(why.get(3).startsWith("Why (r1): request 2 (deliverMedicine by n01"), why.get(3));
        assertTrue(why.get(5).startsWith("Why (r2): request 3 (guidePatient by d01"), why.get(5));
    }

    @Test
    void aFleetScenarioNamesTheRobotOfAFaultAndPlaysOnlyWhatAFleetDoes(@TempDir Path dir) throws Exception {
        Path s = dir.resolve("bad.scenario");
        Files.writeString(s, "scenario hospital\nat 00:00:01 start\nat 00:00:05 fault r9 smoke\n");
        ScenarioFileException e = assertThrows(ScenarioFileException.class, () -> run(s));
        assertTrue(e.getMessage().endsWith(":3: fault names a robot of the fleet first (r1, r2)"), e.getMessage());
        Files.writeString(s, "scenario hospital\nat 00:00:01 start\nat 00:00:05 stop\n");
        e = assertThrows(ScenarioFileException.class, () -> run(s));
        assertTrue(e.getMessage().contains("a fleet's scenario plays request, object, schedule, start, brake, release, fault,"
                + " why; 'stop' is for one robot"), e.getMessage());
    }
}
