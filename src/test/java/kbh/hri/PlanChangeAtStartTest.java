package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * What is printed is what is done: a doctor's request that arrives after schedule and before start moves the
 * order, and start says the plan the robot sets off with, once; why names the arrival that moved it. (Before,
 * no line said so, the last plan line still showed request 1 first, the robot served request 3 first and why
 * named request 2's arrival.)
 */
class PlanChangeAtStartTest {
    @Test
    void startSaysTheOrderTheRobotDrivesAndWhyNamesTheArrivalThatMovedIt() {
        ConsoleRun r = ConsoleRun.run("login n01\nrequest medicine p03 nursesRoom maleWard\n"
                + "request info p04 maleWard nursesRoom\nschedule\nlogin d01\nrequest guide p03 femaleWard vipCabin\n"
                + "start\nwhy\nquit\nquit\n", "--speed", "200");
        assertEquals(0, r.exitCode, r.output);
        List<String> start = r.answerTo("start");
        assertTrue(start.get(0).endsWith("Service rescheduled: request 3 (doctor A. Matin: guidePatient femaleWard ->"
                + " vipCabin), request 1 (nurse A. Mim: deliverMedicine nursesRoom -> maleWard), request 2 (nurse A."
                + " Mim: provideInfo maleWard -> nursesRoom)"), r.output);
        assertTrue(start.get(1).endsWith("Start Service: the robot begins the service loop"), r.output);
        assertEquals(1, r.lines.stream().filter(l -> l.contains("Service rescheduled")).count(), "said once");
        assertTrue(r.answerTo("why").stream().anyMatch(l -> l.contains("request 3 arrived and the Policy-Base placed it"
                + " before request 1, request 2")), r.output);
        assertTrue(r.output.contains("Execution of doctor A. Matin's request 3 (service #1, guide patient) started"),
                r.output);
    }

    @Test
    void aStartWithThePlanScheduleShowedSaysNoPlanAgain() {
        ConsoleRun r = ConsoleRun.run("login n01\nrequest medicine p03 nursesRoom maleWard\nschedule\nstart\nquit\n"
                + "quit\n", "--speed", "200");
        assertEquals(0, r.exitCode, r.output);
        assertEquals(0, r.lines.stream().filter(l -> l.contains("Service rescheduled")).count(), r.output);
    }
}
