package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.memory.MemoryManager;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The hospital's scenario lines of issue 14: attendance (absent, arrive, leave: a task that must find a person
 * who left fails, and the request with it), a user's cancel decided by the Policy-Base's may_cancel/2, the
 * Stop Service, and --json's pose trace.
 */
class HospitalScenarioLanguageTest {
    private static final Path WORLD = KbhHome.worlds().resolve("hospital.world");

    private static ScenarioResult run(Path file) throws InterruptedException {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        return ScenarioRunner.run(ScenarioScript.read(file), kb, WORLD);
    }

    private static Path write(Path dir, String body) throws Exception {
        Path file = dir.resolve("hospital.scenario");
        Files.writeString(file, "scenario hospital\nworld " + WORLD + "\n" + body);
        return file;
    }

    private static String text(ScenarioResult r) {
        return String.join("\n", r.events().stream().map(e -> e.clock() + " " + e.kind() + " " + e.text()).toList());
    }

    private static Timeline.Event event(ScenarioResult r, String kind, String words) {
        return r.events().stream().filter(e -> e.kind().word().equals(kind) && e.text().contains(words)).findFirst()
                .orElseThrow(() -> new AssertionError("no " + kind + " event with '" + words + "' in\n" + text(r)));
    }

    @Test
    void aPersonWhoLeftFailsTheTaskThatNeedsThemAndOneWhoCameBackIsServed() throws Exception {
        ScenarioResult r = run(KbhHome.worlds().resolve("scenarios/hospital-attendance.scenario"));
        // p03 left: the information for her cannot be given at the Male Ward, so request 1 fails there.
        Timeline.Event notMet = event(r, "not_met", "cannot provide the information to p03");
        assertEquals("00:01:23", notMet.clock(), text(r));
        assertTrue(event(r, "service_failed", "patient C. Lee is not at maleWard").simMillis() == notMet.simMillis());
        // p02 left too, but was back (00:00:40) before the medicine reached the Female Ward (00:00:50).
        assertEquals(40_000, event(r, "attendance", "B. Park (p02) is back").simMillis());
        assertEquals("00:00:50", event(r, "task", "hand the medicine to p02").clock());
        assertTrue(r.report().get(0).startsWith("request 1 ") && r.report().get(0).contains("failed (patient C. Lee"
                + " is not at maleWard (attendance: absent))"), String.join("\n", r.report()));
        assertTrue(r.report().get(1).startsWith("request 2 ") && r.report().get(1).endsWith("completed"));
        assertTrue(r.refused(), "a failed request gives exit 1");
    }

    @Test
    void aUsersCancelIsDecidedByMayCancelAndARefusalSaysWhy() throws Exception {
        ScenarioResult r = run(KbhHome.worlds().resolve("scenarios/hospital-attendance.scenario"));
        Timeline.Event refused = event(r, "refused", "may_cancel/2 does not let patient D. Roy (p04) withdraw"
                + " request 2");
        assertEquals(10_000, refused.simMillis());
        assertEquals(2, refused.requestId());
        assertEquals(12_000, event(r, "cancelled", "Request 3 cancelled by p04").simMillis());
        assertTrue(r.report().get(2).endsWith("cancelled (cancelled by p04)"), r.report().get(2));
    }

    @Test
    void stopServiceHaltsTheRobotAndEndsTheRunWhereItStands() throws Exception {
        ScenarioResult r = run(KbhHome.worlds().resolve("scenarios/hospital-attendance.scenario"));
        assertEquals(110_000, event(r, "braked", "Stop Service by the operator").simMillis());
        assertEquals(110_000, event(r, "stopped", "releases no brake").simMillis());
        assertTrue(r.events().stream().noneMatch(e -> e.kind().word().equals("back_at_start")), text(r));
        double fromStart = Math.hypot(r.finalPose().x() + 10.05, r.finalPose().y());
        assertTrue(fromStart > 1, "the robot stopped in the corridor, " + fromStart + " m from the Nurses Room");
    }

    @Test
    void anAbsentPatientIsNotMetWhileOneWhoIsInIs(@TempDir Path dir) throws Exception {
        // The same guidance twice, with p03 away: the meeting fails and the robot does not guide anybody.
        String requests = "at 00:00:05 request d01 guidePatient p03 doctorsRoom vipCabin\nat 00:00:06 start\n";
        ScenarioResult away = run(write(dir, "absent p03\n" + requests));
        assertTrue(text(away).contains("At doctorsRoom: cannot meet p03: patient C. Lee is not at doctorsRoom"),
                text(away));
        assertTrue(away.events().stream().noneMatch(e -> e.text().contains("guide p03 here")), text(away));
        ScenarioResult in = run(write(dir, requests));
        assertTrue(text(in).contains("At vipCabin: guide p03 here"), text(in));
    }

    @Test
    void aLeaveOfNobodyIsNamedWithItsLine(@TempDir Path dir) throws Exception {
        Path file = write(dir, "at 00:00:05 request d01 guidePatient p03 doctorsRoom vipCabin\nat 00:00:06 start\n"
                + "at 00:00:07 leave p33\n");
        ScenarioFileException e = assertThrows(ScenarioFileException.class, () -> run(file));
        assertEquals(file + ":5: 'leave p33' names nobody in the user database", e.getMessage());
    }

    @Test
    void theJsonTraceHoldsThePoseEverySecondAndTheLinesBeforeItAreUnchanged() throws Exception {
        Path file = KbhHome.worlds().resolve("scenarios/hospital.scenario");
        ScenarioResult r;
        try (MemoryManager memory = MemoryManager.empty()) {
            r = ScenarioRunner.run(ScenarioScript.read(file), new KBPlanner(KbhHome.policyBase("hospital"),
                    KBPlanner.DEFAULT_TIME_LIMIT), WORLD, memory, 1000);
        }
        List<PoseTrace.Pose> poses = r.poses();
        long seconds = (long) Math.floor(r.finalPose().time());
        assertEquals(seconds, poses.size(), "a pose each simulated second to the end");
        for (int i = 0; i < poses.size(); i++) {
            assertEquals(i + 1.0, poses.get(i).t(), 1e-9);
        }
        assertEquals(-10.05, poses.get(0).x(), 0.01, "standing at the Nurses Room at 1 s");
        assertTrue(poses.stream().anyMatch(p -> p.x() > 10), "the trace follows the robot east to the VIP Cabin");
        String[] lines = ScenarioText.jsonLines(r).split("\n");
        assertEquals(r.events().size() + 1, lines.length);
        assertTrue(lines[lines.length - 1].contains(",\"trace\":[{\"t\":1.0,\"x\":-10.0500,\"y\":0.0000,"), lines[lines.length - 1]);
        assertTrue(lines[0].startsWith("{\"t\":0.0,\"clock\":\"00:00:00\",\"kind\":\"activated\""), lines[0]);
    }

    @Test
    void theTraceIntervalIsCheckedAndRoundedToPhysicsSteps() {
        assertEquals(1000, PoseTrace.checkedMillis("1"));
        assertEquals(50, PoseTrace.checkedMillis("0.07"));
        assertEquals(3_600_000, PoseTrace.checkedMillis("3600"));
        for (String bad : List.of("0", "-1", "0.01", "NaN", "Infinity", "3601", "1e9", "soon", "")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> PoseTrace.checkedMillis(bad));
            assertTrue(e.getMessage().startsWith("--trace-every takes seconds of simulated time from 0.05"),
                    e.getMessage());
        }
    }
}
