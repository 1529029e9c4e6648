package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** {@code received ID} at the console: the hand-over the robot waits at with {@code --handovers confirmed}. */
class HandOverConsoleTest {
    private static final String FAST = "200";

    @Test
    void theNurseAndThePatientConfirmTheirHandOversAndTheRobotDrivesOnAtEach() {
        ConsoleRun r = ConsoleRun.run(String.join("\n",
                "received 1",
                "login n01",
                "request medicine p02 nursesRoom femaleWard",
                "schedule",
                "start",
                "received 1", // the robot is on its way to the Nurses Room (about 10 s), not waiting yet
                "wait 20",
                "received 1",
                "received one",
                "wait 45", // to the Female Ward takes about 32 s; the robot then waits up to 120 s
                "login p02",
                "received 1",
                "wait",
                "status",
                "quit"), "--speed", FAST, "--handovers", "confirmed");
        assertEquals(0, r.exitCode, r.output);
        assertTrue(r.answerTo("received 1").get(0).startsWith("nobody is logged in: say login USER before you confirm a"
                + " hand-over"), r.output);
        int start = r.indexOf("Start Service", 0);
        r.indexOf("the robot is not waiting at a hand-over of request 1", start);
        int nurse = r.indexOf("Hand-over of request 1 confirmed by n01", start);
        int patient = r.indexOf("Hand-over of request 1 confirmed by p02", nurse);
        r.indexOf("Service #1 completed", patient);
        assertTrue(r.answerTo("received one").contains("received needs the request's number: received ID, e.g."
                + " received 2, when the robot waits at its hand-over"), r.output);
        assertTrue(r.output.lines().noneMatch(l -> l.contains("No confirmation")), r.output);
    }

    @Test
    void withoutTheOptionHandOversAreDoneOnArrivalAndTheConsoleSaysHowToWait() {
        ConsoleRun r = ConsoleRun.run("login n01\nreceived 4\nquit\n", "--speed", FAST);
        assertEquals(List.of("the robot is not waiting at a hand-over of request 4 (it takes hand-overs as done on"
                + " arrival; kbh console --handovers confirmed makes it wait)"), r.answerTo("received 4"), r.output);
    }

    @Test
    void aHandOverModeThatIsNotOneOfTheTwoIsRefusedInOneLine() {
        ConsoleRun r = ConsoleRun.run("quit\n", "--handovers", "sometimes");
        assertEquals(2, r.exitCode, r.output);
        assertEquals(List.of("kbh: --handovers must be immediate (done on arrival) or confirmed (the robot waits for"
                + " received ID), not 'sometimes'"), r.lines, r.output);
    }
}
