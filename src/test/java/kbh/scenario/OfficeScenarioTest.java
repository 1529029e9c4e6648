package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import kbh.util.KbhHome;
import kbh.planner.KBPlanner;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;

/** The office scenarios of section 5.2.4 carried out in the office world, with the execution-time policies. */
class OfficeScenarioTest {
    private static ScenarioResult run(String name) throws InterruptedException {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioScript script = ScenarioScript.read(KbhHome.worlds().resolve("scenarios/" + name + ".scenario"));
        return ScenarioRunner.run(script, kb, KbhHome.worlds().resolve("office.world"));
    }

    private static List<String> deliveredTo(ScenarioResult r) {
        List<String> out = new ArrayList<>();
        for (Timeline.Event e : r.events()) {
            if (e.kind().word().equals("delivered")) {
                out.add(e.text().substring(e.text().lastIndexOf(' ') + 1));
            }
        }
        return out;
    }

    private static List<String> roomsVisited(ScenarioResult r) {
        List<String> out = new ArrayList<>();
        for (Timeline.Event e : r.events()) {
            if (e.kind().word().equals("arrived")) {
                out.add(e.text().replaceAll("Arrived at Room (\\d+).*", "$1"));
            }
        }
        return out;
    }

    /** @return the last event of the round: the Executive Supervisor's shut-down follows it */
    private static Timeline.Event lastBeforeShutdown(ScenarioResult r) {
        List<Timeline.Event> events = r.events();
        assertEquals("shutdown", events.get(events.size() - 1).kind().word());
        return events.get(events.size() - 2);
    }

    @Test
    void theTimelineIsTheSameOnTwoRunsAndRunsThroughTheSupervisor() throws InterruptedException {
        List<Timeline.Event> first = run("office-case3").events();
        List<Timeline.Event> second = run("office-case3").events();
        assertEquals(first, second);
        assertEquals("activated", first.get(0).kind().word());
        assertEquals(0, first.get(0).simMillis());
        assertEquals("shutdown", first.get(first.size() - 1).kind().word());
    }

    @Test
    void case1aIsRefusedBeforeTheRobotMoves() throws InterruptedException {
        ScenarioResult r = run("office-case1a");
        assertTrue(r.refused());
        assertTrue(roomsVisited(r).isEmpty());
        assertTrue(r.trajectory().stream().allMatch(p -> Math.hypot(p.x() + 3.3, p.y()) < 0.01), "the robot stayed at the desk");
    }

    @Test
    void case1bDeliversBothObjectsInOneVisit() throws InterruptedException {
        ScenarioResult r = run("office-case1b");
        assertEquals(List.of("8408"), roomsVisited(r));
        assertEquals(List.of("kim", "kim"), deliveredTo(r));
    }

    @Test
    void case2DeliversBySeniority() throws InterruptedException {
        ScenarioResult r = run("office-case2");
        assertEquals(List.of("8406", "8408", "8410"), roomsVisited(r));
        assertEquals(List.of("ali", "lee", "kim", "park", "smith"), deliveredTo(r));
        assertEquals("back_at_start", lastBeforeShutdown(r).kind().word());
    }

    @Test
    void case3DeliversInThePlannedOrder() throws InterruptedException {
        ScenarioResult r = run("office-case3");
        // The confidential receiver is visited alone; then urgent by seniority (ali, a Director, before kim,
        // though kim shares lee's room); then the regular receivers of room 8410 in one visit.
        assertEquals(List.of("8408", "8406", "8408", "8410"), roomsVisited(r));
        assertEquals(List.of("lee", "lee", "ali", "kim", "park", "smith"), deliveredTo(r));
    }

    @Test
    void absentConfidentialReceiverSendsTheRobotBackWithoutAttemptingTheRest() throws InterruptedException {
        ScenarioResult r = run("office-absent-confidential");
        assertEquals(List.of("8408"), roomsVisited(r));
        assertTrue(deliveredTo(r).isEmpty());
        assertEquals("back_at_start", lastBeforeShutdown(r).kind().word());
        assertEquals(6, r.report().stream().filter(l -> l.contains("re-scheduled")).count(), String.join("\n", r.report()));
        assertFalse(r.refused());
    }

    @Test
    void absentUrgentReceiverIsRetriedOnceAfterTheRest() throws InterruptedException {
        ScenarioResult r = run("office-absent-urgent");
        assertEquals(List.of("8406", "8408", "8410", "8408"), roomsVisited(r));
        assertEquals(List.of("ali", "lee", "park", "smith"), deliveredTo(r));
        assertTrue(r.report().stream().anyMatch(l -> l.contains("kim") && l.contains("give_up, attempt 2")));
    }

    @Test
    void theSimulatedTimeLimitStopsARoundAndNothingIsLost(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
            throws Exception {
        java.nio.file.Path file = dir.resolve("short.scenario");
        java.nio.file.Files.writeString(file, "scenario office\nworld " + KbhHome.worlds().resolve("office.world")
                + "\nobjects " + KbhHome.get().resolve("src/main/prolog/cases/office_case3.P")
                + "\ntime-limit 00:00:30\nat 00:00:05 start\n");
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file), kb, KbhHome.worlds().resolve("office.world"));
        assertFalse(r.completed());
        assertEquals(30_000, Math.round(r.finalPose().time() * 1000));
        assertEquals(6, r.report().stream().filter(l -> l.contains("re-scheduled")).count(), String.join("\n", r.report()));
    }
}
