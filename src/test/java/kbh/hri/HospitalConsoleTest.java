package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The hospital HRI console typed by hand: the scenario of section 5.3.4, and every kind of bad line. */
class HospitalConsoleTest {
    private static final String FAST = "200";

    @Test
    void thesisScenarioTypedByHandServesNurseThenDoctorThenPatient() {
        ConsoleRun r = ConsoleRun.run(String.join("\n",
                "login p02",
                "request info p03 femaleWard maleWard",
                "login n01",
                "request medicine p02 nursesRoom femaleWard",
                "schedule",
                "start",
                // As in the thesis, the doctor asks while the medicine is on its way to the Female Ward
                // (the robot leaves the Nurses Room at about 13 s); asked earlier, at the Nurses Room,
                // the doctor's request would interrupt service 1 at that task boundary.
                "wait 30",
                "login d01",
                "request guide p03 doctorsRoom vipCabin",
                "reschedule",
                "wait",
                "status",
                "quit"), "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        int plan = r.indexOf("Service plan generated: request 2 (nurse A. Mim", 0);
        int s1 = r.indexOf("request 2 (service #1", plan);
        int doctor = r.indexOf("Service request 3 of doctor A. Matin received", s1);
        int s1Done = r.indexOf("Service #1 completed", doctor);
        int s2 = r.indexOf("request 3 (service #2", s1Done);
        int s2Done = r.indexOf("Service #2 completed", s2);
        int s3 = r.indexOf("request 1 (service #3", s2Done);
        int s3Done = r.indexOf("Service #3 completed", s3);
        r.indexOf("Robot back at its start point, in front of Nurses Room", s3Done);
        // After the Female Ward the robot goes to the Doctors Room, not on to the Male Ward.
        assertTrue(r.lines.get(r.indexOf("Target location #3", s1)).contains("Doctors Room"), r.output);
        List<String> status = r.answerTo("status");
        for (int id = 1; id <= 3; id++) {
            String prefix = "  request " + id + " ";
            assertTrue(status.stream().anyMatch(l -> l.startsWith(prefix) && l.endsWith(": completed")),
                    "request " + id + " completed:\n" + String.join("\n", status));
        }
    }

    @Test
    void everyBadLineGetsOneLineAndTheConsoleCarriesOn() {
        List<String> bad = List.of(
                "request guide p03 doctorsRoom vipCabin",      // nobody logged in
                "cancel 1",                                      // nobody logged in
                "login",                                         // no user
                "login zz9",                                     // unknown user
                "dance",                                         // unknown command
                "shedule",                                       // typo
                "schedule now",                                  // extra argument
                "wait soon",                                     // not a number
                "cancel one",                                    // not a number
                "request \"Female Ward",                         // unclosed quote
                "MARK_LOGIN",
                "request guide p03 doctorsRoom",                 // missing TO
                "request guide p03 doctorsRoom vipCabin now",    // extra field
                "request dance p03 doctorsRoom vipCabin",        // unknown service
                "request guide p99 doctorsRoom vipCabin",        // unknown patient
                "request guide d01 doctorsRoom vipCabin",        // not a patient
                "request guide p03 kitchen vipCabin",            // unknown place
                "request guide p03 doctorsRoom vipCabn",          // a typo: the nearest place is named
                "request guide p03 doctorsRoom \"VIP Room\"",    // unknown place label
                "request guide p03 102 vipCabin",                // the same as request 1
                "cancel 42",                                     // no such request
                "release",                                       // not braked
                "wait");                                         // outstanding, but not started
        StringBuilder script = new StringBuilder();
        for (String b : bad) {
            if (b.equals("MARK_LOGIN")) {
                script.append("login d01\nrequest guide p03 doctorsRoom \"VIP Cabin\"\n");
            } else {
                script.append(b).append('\n');
            }
        }
        script.append("request medicine p02 101 \"Female Ward\"\nschedule\nstatus\n");
        ConsoleRun r = ConsoleRun.run(script.toString(), "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        for (String b : bad) {
            if (b.equals("MARK_LOGIN")) {
                continue;
            }
            List<String> answer = r.answerTo(b);
            assertEquals(1, answer.size(), "one line for '" + b + "', got " + answer);
        }
        assertTrue(r.answerTo("request guide p03 doctorsRoom").get(0).contains("has no TO"), r.output);
        assertTrue(r.answerTo("request guide p03 102 vipCabin").get(0).contains("request 1, still outstanding, asks for"
                + " this already"), r.output);
        assertTrue(r.answerTo("shedule").get(0).contains("did you mean schedule?"), r.output);
        assertTrue(r.answerTo("login zz9").get(0).contains("n01 (nurse A. Mim"), r.output);
        // The Policy-Base's location database says why, as on every front-end (the console once had its own check).
        assertTrue(r.answerTo("request guide p03 kitchen vipCabin").get(0).contains("unknown location 'kitchen': the"
                + " location database has no such place"), r.output);
        assertTrue(r.answerTo("request guide p03 doctorsRoom vipCabn").get(0).contains("no place 'vipCabn' in"
                + " hospital.world; did you mean vipCabin (VIP Cabin, 111)?"), r.output);
        assertTrue(r.answerTo("request guide d01 doctorsRoom vipCabin").get(0).contains("is for a patient"), r.output);
        assertTrue(r.answerTo("request guide p03 doctorsRoom vipCabin").get(0).startsWith("nobody is logged in"));
        // The request accepted before the bad lines, and the one after them, are both planned.
        String plan = r.answerTo("schedule").get(0);
        assertTrue(plan.contains("request 1 (doctor A. Matin: guidePatient doctorsRoom -> vipCabin)"), plan);
        // Requests the Policy-Base refused keep their ids on record (status lists them: p99, d01, kitchen, VIP Room,
        // the repeat); a typo the door names (dance, vipCabn) makes no request: so the medicine is request 7.
        assertTrue(plan.contains("request 7 (doctor A. Matin: deliverMedicine nursesRoom -> femaleWard)"), plan);
        // The console says the state the API says: shown in a plan, a request is scheduled.
        assertTrue(r.answerTo("status").stream().filter(l -> l.endsWith(": scheduled")).count() == 2, r.output);
    }

    @Test
    void aPersonLogsInByIdOrByTheOneNameThatIsTheirs() {
        ConsoleRun r = ConsoleRun.run("login Mim\nlogin patient\nlogin zz9\n", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        assertEquals("logged in as n01 (nurse A. Mim, Senior Nurse)", r.answerTo("login Mim").get(0));
        String many = r.answerTo("login patient").get(0);
        assertTrue(many.startsWith("'patient' names 5 people: p01 (patient A. Kim, Emergency Patient), ")
                && many.endsWith("; say login with the id"), many);
        assertTrue(r.answerTo("login zz9").get(0).startsWith("unknown user 'zz9'; the person database has: d01"));
    }

    @Test
    void whatAUserMayNotDoIsRefusedByThePolicyBaseInOneLine() {
        ConsoleRun r = ConsoleRun.run("login d01\nrequest guide p03 doctorsRoom vipCabin\n"
                + "login p02\nrequest medicine p03 nursesRoom vipCabin\ncancel 1\n"
                + "login n01\ncancel 1\n", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        List<String> medicine = r.answerTo("request medicine p03 nursesRoom vipCabin");
        assertTrue(medicine.get(medicine.size() - 1).contains("p02 may not request deliverMedicine for p03: a"
                + " patient may request services only for themselves"), r.output);
        List<String> patientCancels = r.answerTo("cancel 1");
        assertEquals(1, patientCancels.size(), r.output);
        assertTrue(patientCancels.get(0).contains("p02 may not withdraw request 1"), r.output);
        assertTrue(r.output.contains("Request 1 cancelled by n01"), r.output);
    }

    @Test
    void quittingWithARequestWaitingAsksFirstAndAnyOtherCommandCancelsTheQuestion() {
        ConsoleRun r = ConsoleRun.run("login n01\nrequest medicine p02 nursesRoom femaleWard\nquit\npeople\nquit\n"
                + "quit\nstatus\n", "--speed", FAST);
        assertEquals(0, r.exitCode, r.output);
        String question = "1 request is not served yet (request 1) and would be dropped; say quit again to leave"
                + " anyway, or carry on";
        List<String> first = r.answerTo("quit");
        assertEquals(List.of(question), first, r.output);
        // people came between: the next quit asks again, the one after it leaves; status is never read.
        assertEquals(2, r.lines.stream().filter(question::equals).count(), r.output);
        assertTrue(r.output.contains("leaving with 1 request(s) not served: request 1 (deliverMedicine)"), r.output);
        assertTrue(!r.output.contains("kbh> status"), r.output);
    }

    @Test
    void statusAndWhyAfterAnArrivalMidServiceSayTheTaskUnderWayIsFinishedFirst() {
        // The nurse's medicine is on its way to the Female Ward (the robot leaves the Nurses Room at about 14 s and
        // reaches the ward at about 46 s) when the doctor asks: the plan puts the doctor first, the robot finishes
        // the hand-over under way first. The brake holds the robot on that leg while status and why are read.
        ConsoleRun r = ConsoleRun.run(String.join("\n", "login p02", "request info p03 femaleWard maleWard",
                "login n01", "request medicine p02 nursesRoom femaleWard", "start", "wait 25", "brake", "login d01",
                "request guide p03 doctorsRoom vipCabin", "status", "why", "why 2", "why 1", "why 7", "release", "wait"),
                "--speed", "50");
        assertEquals(0, r.exitCode, r.output);
        List<String> status = r.answerTo("status");
        assertTrue(status.contains("  in this order: request 2 (under way), then request 3, then request 1"), r.output);
        assertTrue(status.stream().anyMatch(l -> l.startsWith("  request 2 goes first although the plan in force puts"
                + " request 3 first")), r.output);
        assertTrue(status.stream().anyMatch(l -> l.startsWith("  visits ahead: Female Ward (request 2), Doctors Room"
                + " (request 3)")), r.output);
        assertTrue(status.get(1).contains("going to Female Ward") && status.get(1).endsWith("(request 2)"), r.output);
        List<String> why = r.answerTo("why");
        assertTrue(why.stream().anyMatch(l -> l.matches("  the plan last changed at 00:00:\\d\\d: request 3 arrived and"
                + " the Policy-Base placed it before request 2, request 1 .*")), r.output);
        assertTrue(r.answerTo("why 2").contains("  request 2 is served now (under way)"), r.output);
        assertTrue(r.answerTo("why 1").contains("  request 1 is served after request 2, then request 3"), r.output);
        assertEquals(List.of("there is no request 7; status lists them"), r.answerTo("why 7"), r.output);
        // What was said is what was done: request 2's service ends before request 3's begins, then request 1.
        int done2 = r.indexOf("Service #1 completed", r.lines.indexOf("kbh> wait"));
        int start3 = r.indexOf("doctor A. Matin's request 3 (service #2", done2);
        r.indexOf("patient B. Park's request 1 (service #3", start3);
    }

    @Test
    void aSpeedThatIsNoNumberIsRefusedBeforeTheRobotStarts() {
        for (String speed : new String[] {"NaN", "Infinity", "0", "-3"}) {
            ConsoleRun r = ConsoleRun.run("quit\n", "--speed", speed);
            assertEquals(2, r.exitCode, speed + ": " + r.output);
            assertTrue(r.output.contains("--speed must be more than 0"), r.output);
        }
    }
}
