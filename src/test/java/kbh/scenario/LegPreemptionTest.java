package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;

/**
 * A KBA's variant of the thesis's hospital (examples/hospital-emergency: one clause of leg_policy.P) lets a doctor's
 * request stop the leg under way: the robot turns to the Doctors Room before it reaches the Female Ward, the
 * interrupted service is told by whom, and every request is still served. (HospitalScenarioTest shows the bundled
 * hospital driving the same leg to its end, Table 5.3.4-1.)
 */
class LegPreemptionTest {
    private static ScenarioResult run() throws InterruptedException {
        KBPlanner kb = new KBPlanner(KbhHome.get().resolve("src/main/prolog/examples/hospital-emergency"),
                KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioScript script = ScenarioScript.read(KbhHome.worlds().resolve("scenarios/hospital-emergency.scenario"));
        return ScenarioRunner.run(script, kb, KbhHome.worlds().resolve("hospital.world"));
    }

    @Test
    void aDoctorsRequestTurnsTheRobotMidLegAndEveryRequestIsStillServed() throws InterruptedException {
        ScenarioResult r = run();
        List<Timeline.Event> ev = r.events();
        String table = ScenarioText.table(r);
        assertTrue(r.completed(), table);

        int doctor = HospitalScenarioTest.indexOf(ev, "request", "Service request 3 of doctor A. Matin");
        int stopped = HospitalScenarioTest.indexOf(ev, "preempted", "Leg to femaleWard for request 2 stopped: request 3 preempts it");
        int rescheduled = HospitalScenarioTest.indexOf(ev, "plan", "Service rescheduled: request 3");
        assertTrue(doctor < stopped && stopped < rescheduled, table);
        assertTrue(!ev.get(rescheduled).text().contains("driven to its end"), "the robot turns now: " + table);
        assertEquals(ev.get(doctor).simMillis(), ev.get(stopped).simMillis(), "stopped when the request came");

        // The next leg goes to the Doctors Room; the medicine reaches the Female Ward only after the doctor's task.
        int nextLeg = -1;
        for (int i = stopped; i < ev.size() && nextLeg < 0; i++) {
            nextLeg = ev.get(i).kind().word().equals("leg") ? i : -1;
        }
        assertTrue(nextLeg > 0 && ev.get(nextLeg).text().contains("Doctors Room"), table);
        int interrupted = HospitalScenarioTest.indexOf(ev, "service_interrupted", "interrupted by the higher-priority request 3");
        int metAtDoctors = HospitalScenarioTest.indexOf(ev, "task", "meet p03");
        int medicineHanded = HospitalScenarioTest.indexOf(ev, "task", "hand the medicine to p02");
        assertTrue(interrupted < metAtDoctors && metAtDoctors < medicineHanded, table);
        for (String line : r.report()) {
            assertTrue(line.endsWith("completed"), line);
        }

        ScenarioResult again = run();
        assertEquals(ev.stream().map(e -> e.simMillis() + " " + e.text()).toList(),
                again.events().stream().map(e -> e.simMillis() + " " + e.text()).toList(), "same scenario, same timeline");
    }
}
