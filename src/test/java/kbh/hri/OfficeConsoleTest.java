package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The office HRI console typed by hand: case 3 of section 5.2.4, and the office's bad lines. */
class OfficeConsoleTest {
    private static final String FAST = "200";

    @Test
    void case3TypedByHandDeliversInThePlannedOrder() {
        ConsoleRun r = ConsoleRun.run(String.join("\n",
                "login secretary",
                "request Notes smith regular",
                "request Notes ali urgent",
                "request Mail kim urgent",
                "request Fax lee confidential",
                "request Fax park regular",
                "request Mail lee confidential",
                "schedule",
                "why",
                "start",
                "wait",
                "status"), "--world", "office", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        String plan = r.answerTo("schedule").get(0);
        assertTrue(plan.contains("visits Room 8408 (lee), Room 8406 (ali), Room 8408 (kim), Room 8410 (park, smith)"),
                r.output);
        assertTrue(plan.contains("persons [lee, ali, kim, park, smith], locations [8408, 8406, 8410]"), r.output);
        List<String> why = r.answerTo("why");
        assertTrue(why.get(why.size() - 1).contains("Room 8408 is visited twice"), r.output);
        assertTrue(r.answerTo("why").get(0).contains("confidential receiver"), r.output);
        // lee (confidential) is visited alone; ali (Director) comes before kim (urgent) though kim shares lee's room.
        List<String> delivered = new ArrayList<>();
        for (String l : r.lines) {
            int at = l.indexOf(") to ");
            if (l.contains("] Delivered object") && at > 0) {
                delivered.add(l.substring(at + 5));
            }
        }
        assertEquals(List.of("lee", "lee", "ali", "kim", "park", "smith"), delivered, r.output);
        r.indexOf("Robot back at secretaryDesk; reporting: 6 delivered", 0);
        // The Executive Supervisor is in service, and the round is over: the robot waits at the desk.
        assertTrue(r.answerTo("status").get(0).contains("state IN_SERVICE"), r.output);
        assertTrue(r.answerTo("status").get(1).contains("Secretary's Desk, waiting for requests"), r.output);
        List<String> objects = r.answerTo("status").stream().filter(l -> l.startsWith("  object ")).toList();
        assertEquals(6, objects.size(), r.output);
        assertTrue(objects.stream().allMatch(l -> l.endsWith(": delivered")), String.join("\n", objects));
    }

    @Test
    void theStatusDuringARoundTellsTheObjectsOnItFromThoseWaitingForTheNext() {
        ConsoleRun r = ConsoleRun.run("login secretary\nrequest Mail kim urgent\nrequest Notes park\nstart\n"
                + "request Fax lee\nstatus\nwait\nstatus\n", "--world", "office", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        List<String> during = r.answerTo("status");
        String all = String.join("\n", during);
        assertTrue(during.stream().anyMatch(l -> l.startsWith("  in this order: request")), all);
        assertTrue(during.stream().anyMatch(l -> l.startsWith("  plan in force for the next round: ")
                && l.contains("lee")), all);
        assertTrue(during.stream().anyMatch(l -> l.startsWith("  object 3 (Fax for lee") && l.endsWith("waiting for a round")),
                all);
        assertTrue(during.stream().anyMatch(l -> l.startsWith("  object 2 (Notes for park")
                && (l.contains("on the round under way") || l.contains("being served"))), all);
        // After the round: the two on it delivered, the third still waits (no second start was given).
        List<String> after = r.lines.subList(r.lines.lastIndexOf("kbh> status") + 1, r.lines.size());
        assertTrue(after.stream().anyMatch(l -> l.startsWith("  object 1 (Mail for kim") && l.endsWith(": delivered")),
                String.join("\n", after));
        assertTrue(after.stream().anyMatch(l -> l.startsWith("  object 3 (Fax for lee") && l.endsWith("waiting for a round")),
                String.join("\n", after));
    }

    @Test
    void anObjectWithdrawnDuringTheRoundIsSaidToComeBackWithTheRobot() {
        ConsoleRun r = ConsoleRun.run("login secretary\nrequest Mail kim urgent\nrequest Notes park\nstart\nwait 10\n"
                + "cancel 2\nwait\n", "--world", "office", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        r.indexOf("Request 2 cancelled by secretary; its object stays on board and goes back to secretaryDesk with the"
                + " robot", 0);
        r.indexOf("Robot back at secretaryDesk; reporting: 1 delivered, 1 withdrawn and brought back", 0);
        assertTrue(!r.output.contains("Delivered object 2"), r.output);
    }

    @Test
    void aPlanThePolicyBaseRefusesAtStartIsSaidOnce() {
        ConsoleRun r = ConsoleRun.run("login secretary\nrequest Fax lee confidential\nrequest CD kim confidential\n"
                + "start\n", "--world", "office", "--speed", FAST);
        List<String> start = r.answerTo("start");
        assertEquals(1, start.stream().filter(l -> l.contains("Too many confidential receivers")).count(), r.output);
        assertTrue(start.stream().anyMatch(l -> l.startsWith("not started: the plan is refused (above)")), r.output);
    }

    @Test
    void badLinesGetOneLineAndAWaitingObjectIsStillPlanned() {
        List<String> bad = List.of(
                "login mrx",                           // unknown person
                "request Notes",                       // no receiver
                "request Notes nobody",                // unknown receiver
                "request Notes kim secret",            // unknown flag
                "cancel 9",                            // no such object
                "wait",                                // objects wait, robot not out
                "release",                             // not braked
                "frobnicate");                         // unknown command
        String script = "request Notes smith\nlogin secretary\nrequest Mail kim urgent\n" + String.join("\n", bad)
                + "\nschedule\nstatus\n";
        ConsoleRun r = ConsoleRun.run(script, "--world", "office", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        assertEquals(1, r.answerTo("request Notes smith").size(), r.output);
        assertTrue(r.answerTo("request Notes smith").get(0).startsWith("nobody is logged in"), r.output);
        for (String b : bad) {
            assertEquals(1, r.answerTo(b).size(), "one line for '" + b + "': " + r.answerTo(b));
        }
        assertTrue(r.answerTo("request Notes nobody").get(0).contains("Unknown receiver(s): nobody"), r.output);
        // The bad login left the secretary logged in, and her object is planned.
        assertTrue(r.answerTo("schedule").get(0).contains("persons [kim]"), r.output);
        assertTrue(r.answerTo("status").get(0).contains("logged in: secretary"), r.output);
    }
}
