package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import kbh.util.KbhHome;
import kbh.planner.KBPlanner;
import kbh.util.Timeline;
import org.junit.jupiter.api.Test;

/** The hospital scenario of section 5.3.4 end to end: the thesis's order of events, computed, and repeatable. */
class HospitalScenarioTest {
    private static ScenarioResult runBundled() throws InterruptedException {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioScript script = ScenarioScript.read(KbhHome.worlds().resolve("scenarios/hospital.scenario"));
        return ScenarioRunner.run(script, kb, KbhHome.worlds().resolve("hospital.world"));
    }

    /** @return the index of the first event of this kind whose text holds the part (the tests of this package use it) */
    static int indexOf(List<Timeline.Event> events, String kind, String textPart) {
        for (int i = 0; i < events.size(); i++) {
            if (events.get(i).kind().word().equals(kind) && events.get(i).text().contains(textPart)) {
                return i;
            }
        }
        throw new AssertionError("no " + kind + " event containing '" + textPart + "' in " + events);
    }

    private static int indexOf(List<Timeline.Event> events, String kind, long requestId) {
        for (int i = 0; i < events.size(); i++) {
            if (events.get(i).kind().word().equals(kind) && events.get(i).requestId() == requestId) {
                return i;
            }
        }
        throw new AssertionError("no " + kind + " event of request " + requestId + " in " + events);
    }

    @Test
    void timelineHasTheThesisOrderAndTheSameRunGivesTheSameTimeline() throws InterruptedException {
        ScenarioResult first = runBundled();
        List<Timeline.Event> ev = first.events();
        assertTrue(first.completed(), ScenarioText.table(first));

        int initialPlan = indexOf(ev, "plan", "Service plan generated: request 2 (nurse");
        assertTrue(ev.get(initialPlan).text().indexOf("request 2") < ev.get(initialPlan).text().indexOf("request 1"),
                "initial plan: nurse's request before the patient's");
        int s1Started = indexOf(ev, "service_started", 2);
        int doctorArrives = indexOf(ev, "request", 3);
        assertTrue(ev.get(doctorArrives).text().contains("doctor A. Matin"), ev.get(doctorArrives).text());
        int revised = indexOf(ev, "plan", "Service rescheduled: request 3");
        // What is printed is what is done: the robot is on its leg to the Female Ward for request 2, which it drives
        // to its end (and so finishes request 2) before it follows the new order.
        assertTrue(ev.get(revised).text().endsWith("; first the leg under way, to femaleWard for request 2, is driven"
                + " to its end"), ev.get(revised).text());
        int s1Done = indexOf(ev, "service_completed", 2);
        int s2Started = indexOf(ev, "service_started", 3);
        int s2Done = indexOf(ev, "service_completed", 3);
        int s3Started = indexOf(ev, "service_started", 1);
        int s3Done = indexOf(ev, "service_completed", 1);
        int home = indexOf(ev, "back_at_start", "in front of Nurses Room");
        int[] order = {initialPlan, s1Started, doctorArrives, revised, s1Done, s2Started, s2Done, s3Started, s3Done, home};
        for (int i = 1; i < order.length; i++) {
            assertTrue(order[i - 1] < order[i], "event order broken at step " + i + ":\n" + ScenarioText.table(first));
        }
        // The doctor's request arrives while service 1 (the nurse's medicine) is on its way.
        assertTrue(ev.get(doctorArrives).simMillis() > ev.get(s1Started).simMillis());
        assertTrue(ev.get(doctorArrives).simMillis() < ev.get(s1Done).simMillis());
        // After the doctor, the robot goes to the Doctors Room, not on to the Male Ward.
        int nextLeg = indexOf(ev, "leg", "Target location #3");
        assertTrue(ev.get(nextLeg).text().contains("Doctors Room"), ev.get(nextLeg).text());
        // Back where it started, in the corridor in front of the Nurses Room (the world's robot start).
        var start = first.world().robot();
        assertTrue(Math.hypot(first.finalPose().x() - start.x(), first.finalPose().y() - start.y()) < 0.3,
                "final pose " + first.finalPose());
        for (String line : first.report()) {
            assertTrue(line.endsWith("completed"), line);
        }

        ScenarioResult second = runBundled();
        assertEquals(texts(first.events()), texts(second.events()), "same scenario, same timeline");
        assertEquals(Double.doubleToLongBits(first.finalPose().x()), Double.doubleToLongBits(second.finalPose().x()));
    }

    private static List<String> texts(List<Timeline.Event> events) {
        List<String> out = new ArrayList<>();
        for (Timeline.Event e : events) {
            out.add(e.simMillis() + " " + e.kind() + " " + e.text());
        }
        return out;
    }
}
