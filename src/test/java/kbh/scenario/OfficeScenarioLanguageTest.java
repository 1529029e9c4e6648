package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.planner.FactsFileException;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The office's scenario lines of issue 14: attendance that changes during a run (arrive, leave), brake,
 * release, cancel (by the operator or by a user), stop, more than one round, and a persons file.
 */
class OfficeScenarioLanguageTest {
    private static final Path WORLD = KbhHome.worlds().resolve("office.world");

    private static ScenarioResult run(Path file) throws InterruptedException {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT);
        return ScenarioRunner.run(ScenarioScript.read(file), kb, WORLD);
    }

    private static ScenarioResult bundled(String name) throws InterruptedException {
        return run(KbhHome.worlds().resolve("scenarios/" + name + ".scenario"));
    }

    private static Path write(Path dir, String body) throws Exception {
        Path file = dir.resolve("office.scenario");
        Files.writeString(file, "scenario office\nworld " + WORLD + "\n" + body);
        return file;
    }

    /** @return the index of the first event of this kind whose text holds the words; fails when there is none */
    private static int at(ScenarioResult r, String kind, String words) {
        List<Timeline.Event> events = r.events();
        for (int i = 0; i < events.size(); i++) {
            if (events.get(i).kind().word().equals(kind) && events.get(i).text().contains(words)) {
                return i;
            }
        }
        throw new AssertionError("no " + kind + " event with '" + words + "' in\n" + text(r));
    }

    private static long millis(ScenarioResult r, String kind, String words) {
        return r.events().get(at(r, kind, words)).simMillis();
    }

    private static String text(ScenarioResult r) {
        return String.join("\n", r.events().stream().map(e -> e.clock() + " " + e.kind() + " " + e.text()).toList());
    }

    @Test
    void anUrgentObjectIsRetriedAfterTheRemainingOnesAndDeliveredToTheReceiverWhoCameBack() throws Exception {
        ScenarioResult r = bundled("office-urgent-retry");
        // The thesis's retry_after_remaining: kim is away at the first visit, arrives while the robot is in
        // Room 8410, and the retry after the remaining objects finds her in.
        int failed = at(r, "not_delivered", "object 1 (urgent) to kim: kim is not present; policy says"
                + " retry_after_remaining");
        int arrives = at(r, "attendance", "B. Kim (kim) arrives");
        int remaining = at(r, "delivered", "object 4 (Notes, urgent) to smith");
        int retried = at(r, "delivered", "Delivered object 1 (Mail, urgent) to kim on attempt 2");
        assertTrue(failed < arrives && arrives < remaining && remaining < retried, text(r));
        assertEquals("00:01:02", r.events().get(failed).clock(), "the first attempt at Room 8408");
        assertEquals(80_000, r.events().get(arrives).simMillis(), "the scripted arrival");
        assertTrue(r.events().get(retried).simMillis() > r.events().get(remaining).simMillis(), text(r));
        assertTrue(r.report().contains("object 1 (Mail for kim, urgent): delivered on attempt 2"),
                String.join("\n", r.report()));
        assertTrue(r.completed() && !r.refused());

        // Without her arrival the same round gives the object up at the retry: the arrival made the difference.
        ScenarioResult away = bundled("office-absent-urgent");
        assertTrue(away.report().stream().anyMatch(l -> l.contains("kim") && l.contains("give_up, attempt 2")),
                String.join("\n", away.report()));
    }

    @Test
    void aReceiverWhoLeavesBeforeTheRobotComesIsNotServed(@TempDir Path dir) throws Exception {
        ScenarioResult r = run(write(dir, "at 00:00:02 object 1 Mail kim 0 0\nat 00:00:05 start\n"
                + "at 00:00:10 leave kim\n"));
        assertTrue(millis(r, "attendance", "B. Kim (kim) leaves") < millis(r, "not_delivered", "kim is not present"),
                text(r));
        assertTrue(r.report().contains("object 1 (Mail for kim, regular): NOT delivered, kim is not present"
                + " (give_up, attempt 1)"), String.join("\n", r.report()));
    }

    @Test
    void twoRoundsWithABrakeAndACancel() throws Exception {
        ScenarioResult r = bundled("office-two-rounds");
        assertEquals(15_000, millis(r, "braked", "a visitor in the way"));
        assertEquals(20_000, millis(r, "released", ""));
        assertEquals(30_000, millis(r, "cancelled", "Request 2 cancelled by the scenario"));
        assertEquals(45_000, millis(r, "refused", "the robot is out on a round"));
        long firstBack = millis(r, "back_at_start", "1 delivered");
        long secondRound = r.events().stream().filter(e -> e.kind().word().equals("start")).skip(1).findFirst()
                .orElseThrow(() -> new AssertionError("one round only:\n" + text(r))).simMillis();
        assertEquals(180_000, secondRound);
        assertTrue(firstBack < secondRound && secondRound < millis(r, "delivered", "object 3 (Notes, urgent) to ali"),
                text(r));
        assertFalse(r.events().stream().anyMatch(e -> e.kind().word().equals("arrived") && e.text().contains("8410")),
                "the withdrawn report's room is not visited:\n" + text(r));
        assertEquals(List.of("object 1 (Mail for kim, regular): delivered",
                "object 2 (Report for park, regular): cancelled (cancelled by the scenario)",
                "object 3 (Notes for ali, urgent): delivered"), r.report());
        assertTrue(r.completed() && !r.refused());
    }

    @Test
    void aUserCancelIsDecidedByThePolicyBaseAndADeskObjectIsTakenBack(@TempDir Path dir) throws Exception {
        ScenarioResult r = run(write(dir, "at 00:00:01 object 1 Mail kim 0 0\nat 00:00:01 object 2 Report park 0 0\n"
                + "at 00:00:01 object 3 CD smith 0 0\nat 00:00:02 cancel 3\nat 00:00:05 start\n"
                + "at 00:00:06 cancel 1 by kim\nat 00:00:07 cancel 2 by secretary\n"));
        assertTrue(text(r).contains("Object 3 taken back from the secretary's desk before it went out"), text(r));
        assertTrue(text(r).contains("The secretary requests the delivery of 2 object(s)"), text(r));
        assertTrue(text(r).contains("the Policy-Base's may_cancel/2 does not let B. Kim (kim) withdraw request 1"),
                text(r));
        assertTrue(text(r).contains("Request 2 cancelled by secretary"), text(r));
        assertTrue(r.report().contains("object 1 (Mail for kim, regular): delivered"), String.join("\n", r.report()));
    }

    @Test
    void aStopThatNothingReleasesEndsTheRunWhereTheRobotStands(@TempDir Path dir) throws Exception {
        ScenarioResult r = run(write(dir, "at 00:00:02 object 1 Report park 0 0\nat 00:00:05 start\n"
                + "at 00:00:20 stop\n"));
        assertEquals(20_000, millis(r, "braked", "Stop Service by the operator"));
        assertEquals(20_000, millis(r, "stopped", "releases no brake"));
        assertEquals(20_000, Math.round(r.finalPose().time() * 1000));
        assertTrue(r.report().get(0).contains("re-scheduled for the next round"), String.join("\n", r.report()));
        assertTrue(r.completed(), "the run did what the scenario asked");
    }

    @Test
    void aPersonsFileReplacesThePersonDatabase(@TempDir Path dir) throws Exception {
        Path persons = dir.resolve("persons.csv");
        Files.writeString(persons, "id,name,designation,start_date,room,attendance\n"
                + "zed,Z. Zed,Director,200001,8410,Present\nkim,B. Kim,Res. Scientist,200407,8408,Absent\n");
        ScenarioResult r = run(write(dir, "persons " + persons + "\nat 00:00:02 object 1 Mail zed 0 1\n"
                + "at 00:00:02 object 2 Mail kim 0 0\nat 00:00:05 start\n"));
        assertTrue(text(r).contains("Delivered object 1 (Mail, urgent) to zed"), text(r));
        assertTrue(text(r).contains("kim is not present"), "the file's attendance holds:\n" + text(r));

        // An object for somebody the file leaves out is refused as for an unknown receiver.
        ScenarioResult ali = run(write(dir, "persons " + persons + "\nat 00:00:02 object 1 Mail ali 0 0\n"
                + "at 00:00:05 start\n"));
        assertTrue(ali.refused(), text(ali));
    }

    @Test
    void aBadPersonsFileIsNamedWithItsLine(@TempDir Path dir) throws Exception {
        Path persons = dir.resolve("persons.csv");
        Files.writeString(persons, "id,name,designation,start_date,room,attendance\nzed,Z. Zed,Director,soon,8410,"
                + "Present\n");
        FactsFileException e = assertThrows(FactsFileException.class, () -> run(write(dir, "persons " + persons
                + "\nat 00:00:05 start\n")));
        assertTrue(e.getMessage().startsWith(persons + ":2"), e.getMessage());
    }

    @Test
    void anArrivalOfNobodyIsNamedWithItsLineBeforeTheRun(@TempDir Path dir) throws Exception {
        Path file = write(dir, "at 00:00:02 object 1 Mail kim 0 0\nat 00:00:05 start\nat 00:00:06 arrive kimm\n");
        ScenarioFileException e = assertThrows(ScenarioFileException.class, () -> run(file));
        assertEquals(file + ":5: 'arrive kimm' names nobody in the person database", e.getMessage());
        Path byNobody = write(dir, "at 00:00:02 object 1 Mail kim 0 0\nat 00:00:05 start\nat 00:00:06 cancel 1 by x\n");
        ScenarioFileException e2 = assertThrows(ScenarioFileException.class, () -> run(byNobody));
        assertTrue(e2.getMessage().startsWith(byNobody + ":5: 'by x' names nobody who may use the HRI Panel"),
                e2.getMessage());
        Path startByNobody = write(dir, "at 00:00:02 object 1 Mail kim 0 0\nat 00:00:05 start by kimm\n");
        ScenarioFileException e3 = assertThrows(ScenarioFileException.class, () -> run(startByNobody));
        assertTrue(e3.getMessage().startsWith(startByNobody + ":4: 'by kimm' names nobody who may use the HRI"
                + " Panel"), e3.getMessage());
    }
}
