package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import kbh.world.Place;
import kbh.world.Point2;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Hand-overs and cancellation follow the Policy-Base (issue 14, item 4): with "handovers confirmed" the robot waits
 * at a hand-over for a scripted "received ID" as long as handover_policy.P says, then applies its failure action;
 * a request broken off runs its cancellation procedure, and the robot really drives the goods or the patient there.
 * The office's hand-over: {@link OfficeHandOverScenarioTest} (one Policy-Base per process).
 */
class HandOverScenarioTest {
    private static KBPlanner hospital;
    @TempDir
    Path dir;

    @BeforeAll
    static void load() {
        hospital = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
    }

    private static final String MEDICINE = """
            scenario hospital
            world %s
            %s
            at 00:00:35 request n01 deliverMedicine p02 nursesRoom femaleWard
            at 00:00:37 schedule
            at 00:00:40 start
            """;

    private ScenarioResult run(KBPlanner kb, String world, String text) throws IOException, InterruptedException {
        Path file = Files.writeString(dir.resolve("test.scenario"), text);
        return ScenarioRunner.run(ScenarioScript.read(file), kb, KbhHome.worlds().resolve(world));
    }

    private ScenarioResult medicine(String handOvers, String... lines) throws IOException, InterruptedException {
        String text = String.format(MEDICINE, KbhHome.worlds().resolve("hospital.world"), handOvers)
                + String.join("\n", lines) + "\n";
        return run(hospital, "hospital.world", text);
    }

    private static Timeline.Event first(ScenarioResult r, String kind) {
        return r.events().stream().filter(e -> e.kind().word().equals(kind)).findFirst()
                .orElseThrow(() -> new AssertionError("no " + kind + " event in\n" + ScenarioText.table(r)));
    }

    private static List<Timeline.Event> all(ScenarioResult r, String kind) {
        return r.events().stream().filter(e -> e.kind().word().equals(kind)).toList();
    }

    /** @return the nearest the robot came to the place between two simulated times (the path is sampled each 0.5 s) */
    private static double nearest(ScenarioResult r, String place, long fromMs, long toMs) {
        Place p = r.world().findPlace(place).orElseThrow();
        double best = Double.POSITIVE_INFINITY;
        List<Point2> path = r.trajectory();
        for (int i = (int) (fromMs / 500); i <= Math.min(path.size() - 1, toMs / 500); i++) {
            best = Math.min(best, Math.hypot(path.get(i).x() - p.x(), path.get(i).y() - p.y()));
        }
        return best;
    }

    @Test
    void confirmedHandOversLetTheRobotDriveOnAtTheConfirmation() throws Exception {
        // The robot reaches the Nurses Room at 00:00:50 and the Female Ward 32 s after it leaves (measured).
        ScenarioResult r = medicine("handovers confirmed", "at 00:01:00 received 1", "at 00:01:50 received 1");
        List<Timeline.Event> waits = all(r, "handover_wait");
        assertEquals(2, waits.size(), ScenarioText.table(r));
        assertTrue(waits.get(0).text().contains("waiting up to 60 s"), waits.get(0).text());
        assertTrue(waits.get(1).text().contains("waiting up to 120 s"), waits.get(1).text());
        List<Timeline.Event> confirmed = all(r, "handover_confirmed");
        assertEquals(List.of(60_000L, 110_000L), confirmed.stream().map(Timeline.Event::simMillis).toList(),
                ScenarioText.table(r));
        // The robot stood at the Nurses Room until the nurse confirmed, and set off to the ward at that moment.
        Timeline.Event toWard = r.events().stream().filter(e -> e.kind().word().equals("leg")
                && e.text().contains("hand the medicine")).findFirst().orElseThrow();
        assertEquals(60_000L, toWard.simMillis());
        assertTrue(nearest(r, "nursesRoom", 51_000, 59_000) < 0.3, "the robot stood at the Nurses Room while it waited");
        assertEquals(110_000L, first(r, "service_completed").simMillis(), ScenarioText.table(r));
        assertTrue(all(r, "handover_timeout").isEmpty());
        assertTrue(r.completed() && !r.refused(), String.join("\n", r.report()));
    }

    @Test
    void anUnconfirmedHandOverFailsByThePolicyAndTheMedicineGoesBack() throws Exception {
        ScenarioResult r = medicine("handovers confirmed", "at 00:00:45 received 1", "at 00:01:00 received 1");
        // Too early (still driving to the Nurses Room): refused, not kept for later.
        Timeline.Event early = first(r, "refused");
        assertEquals(45_000L, early.simMillis());
        assertTrue(early.text().contains("not waiting at a hand-over of request 1"), early.text());
        Timeline.Event wait = all(r, "handover_wait").get(1);
        Timeline.Event timeout = first(r, "handover_timeout");
        assertEquals(wait.simMillis() + 120_000, timeout.simMillis(), "handover_wait/3 gives the hand 120 s");
        Timeline.Event failed = first(r, "handover_failed");
        assertTrue(failed.text().contains("nobody confirmed 'hand the medicine to p02'; policy says give_up"),
                failed.text());
        assertTrue(first(r, "service_failed").text().contains("was not confirmed in time"));
        Timeline.Event procedure = first(r, "cancellation_procedure");
        assertTrue(procedure.text().contains("bring the medicine back to nursesRoom"), procedure.text());
        Timeline.Event back = first(r, "cancellation_done");
        assertTrue(back.text().contains("the medicine is back in nursesRoom"), back.text());
        assertTrue(back.simMillis() > timeout.simMillis());
        assertTrue(nearest(r, "nursesRoom", back.simMillis() - 1000, back.simMillis()) < 0.5,
                "the robot drove the medicine back to the Nurses Room");
        assertTrue(r.report().get(0).contains("failed"), r.report().get(0));
        assertTrue(r.refused(), "a failed request makes the scenario exit 1");
    }

    @Test
    void withoutTheLineHandOversAreDoneOnArrivalAndReceivedIsRefused() throws Exception {
        ScenarioResult r = medicine("", "at 00:00:50 received 1");
        assertTrue(all(r, "handover_wait").isEmpty(), ScenarioText.table(r));
        Timeline.Event refused = first(r, "refused");
        assertTrue(refused.text().contains("no 'handovers confirmed' line"), refused.text());
        assertTrue(r.report().get(0).contains("completed"), r.report().get(0));
    }

    @Test
    void aCancelAfterTheMedicineWasTakenBringsItBack() throws Exception {
        ScenarioResult r = medicine("", "at 00:01:05 cancel 1"); // on the way to the Female Ward
        Timeline.Event back = first(r, "cancellation_done");
        assertTrue(back.text().contains("the medicine is back in nursesRoom (request 1)"), back.text());
        assertTrue(nearest(r, "nursesRoom", back.simMillis() - 1000, back.simMillis()) < 0.5);
        assertTrue(r.events().stream().noneMatch(e -> e.text().contains("At femaleWard")),
                "the medicine was not handed over");
        assertTrue(r.report().get(0).contains("cancelled"), r.report().get(0));
    }

    @Test
    void aCancelWhileTheRobotWaitsAtTheHandOverEndsTheWaitAndBringsTheMedicineBack() throws Exception {
        // The robot waits at the Female Ward from 00:01:32; the patient's provideInfo waits behind it.
        ScenarioResult r = medicine("handovers confirmed", "at 00:00:36 request p02 provideInfo p03 femaleWard maleWard",
                "at 00:01:00 received 1", "at 00:01:40 cancel 1");
        assertTrue(all(r, "handover_timeout").isEmpty(), ScenarioText.table(r));
        Timeline.Event back = first(r, "cancellation_done");
        assertTrue(back.text().contains("the medicine is back in nursesRoom (request 1)"), back.text());
        assertEquals(100_000L, first(r, "cancellation_procedure").simMillis(), "the wait ended at the cancel");
        // The withdrawn service is not said to be interrupted by the next one, nor to resume.
        assertTrue(all(r, "service_interrupted").isEmpty(), ScenarioText.table(r));
        assertTrue(r.report().stream().anyMatch(l -> l.startsWith("request 2") && l.endsWith("completed")));
    }

    @Test
    void aCancelBeforeAnythingWasTakenHasNothingToBringBack() throws Exception {
        ScenarioResult r = medicine("", "at 00:00:45 cancel 1"); // still driving to the Nurses Room
        assertTrue(all(r, "cancellation_procedure").isEmpty(), ScenarioText.table(r));
        assertTrue(r.report().get(0).contains("cancelled"), r.report().get(0));
    }

    @Test
    void aCancelWhileGuidingAPatientTakesThemToTheSafePlace() throws Exception {
        String bundled = Files.readString(KbhHome.worlds().resolve("scenarios/hospital.scenario"))
                .replace("world ../hospital.world", "world " + KbhHome.worlds().resolve("hospital.world"));
        // p03 is met in the Doctors Room at 00:01:43 and guided towards the VIP Cabin (the bundled timeline).
        ScenarioResult r = run(hospital, "hospital.world", bundled + "at 00:02:00 cancel 3\n");
        Timeline.Event cancelled = first(r, "cancelled");
        assertEquals(120_000L, cancelled.simMillis());
        Timeline.Event procedure = first(r, "cancellation_procedure");
        assertTrue(procedure.text().contains("request 3: take p03 to nursesRoom, where a nurse looks after them"),
                procedure.text());
        Timeline.Event safe = first(r, "cancellation_done");
        assertTrue(safe.text().contains("p03 is left in the care of the nurses in nursesRoom"), safe.text());
        assertTrue(nearest(r, "nursesRoom", safe.simMillis() - 1000, safe.simMillis()) < 0.5,
                "the robot drove p03 to the Nurses Room");
        assertTrue(nearest(r, "vipCabin", cancelled.simMillis(), safe.simMillis()) > 1.0,
                "the guidance stopped: the robot did not go on to the VIP Cabin");
        // Then the patient's provideInfo is served as before.
        Timeline.Event next = r.events().stream().filter(e -> e.kind().word().equals("service_started")
                && e.requestId() == 1).findFirst().orElseThrow();
        assertTrue(next.simMillis() >= safe.simMillis());
        assertTrue(r.report().stream().anyMatch(l -> l.startsWith("request 3") && l.contains("cancelled")));
        assertTrue(r.report().stream().anyMatch(l -> l.startsWith("request 1") && l.endsWith("completed")));
    }

    @Test
    void badHandOverAndReceivedLinesAreNamed() throws IOException {
        Path bad = Files.writeString(dir.resolve("bad.scenario"), "scenario hospital\nhandovers sometimes\n");
        ScenarioFileException e = assertThrows(ScenarioFileException.class, () -> ScenarioScript.read(bad));
        assertTrue(e.getMessage().endsWith("bad.scenario:2: write 'handovers confirmed' (the robot waits at each"
                + " hand-over for 'at hh:mm:ss received ID') or 'handovers immediate' (the default)"), e.getMessage());
        Path id = Files.writeString(dir.resolve("id.scenario"), "scenario hospital\nat 00:00:01 start\n"
                + "at 00:00:02 received p02\n");
        e = assertThrows(ScenarioFileException.class, () -> ScenarioScript.read(id));
        assertTrue(e.getMessage().endsWith("id.scenario:3: received takes a request's number (1, 2, ...), not 'p02'"),
                e.getMessage());
        Path plain = Files.writeString(dir.resolve("plain.scenario"), "scenario hospital\nat 00:00:01 start\n");
        assertFalse(ScenarioScript.read(plain).handOversConfirmed(), "hand-overs are done on arrival by default");
    }
}
