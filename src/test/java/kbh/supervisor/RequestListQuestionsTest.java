package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Set;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.setting.PolicySetting;
import kbh.sim.SimWorld;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;

/**
 * What a panel's list of requests costs the Policy-Base (GET /api/requests asks which of them the caller may
 * cancel): one goal carries the outstanding requests as its facts and asks may_cancel/2 for all of them, so the
 * questions do not grow with the list and the facts sent grow linearly. Before, each request rewrote all N
 * (2N goals and N squared facts).
 */
class RequestListQuestionsTest {
    private static final List<String> PLACES = List.of("nursesRoom", "doctorsRoom", "supportRoom", "drugStore",
            "receptionRoom", "intensiveCareUnit", "dinningRoom", "diagnosticLab", "femaleWard", "maleWard",
            "vipCabin");
    private static final List<String> SERVICES = List.of("guidePatient", "provideInfo", "deliverMedicine");

    /** @return a supervisor of the hospital world on the Policy-Base, activated */
    private static ExecutiveSupervisor supervisor(KBPlanner kb) {
        WorldModel world = WorldModel.load(KbhHome.worlds().resolve("hospital.world"));
        ExecutiveSupervisor es = new ExecutiveSupervisor(new PolicySetting(kb, world),
                new Controller(new SimWorld(world, false)), new Timeline());
        es.activate();
        return es;
    }

    /**
     * @return goals asked, facts written through the Java side and Prolog inferences of two cancellable-by
     *     questions with n requests outstanding
     */
    private static long[] cost(int n) {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital-scalable"), KBPlanner.DEFAULT_TIME_LIMIT);
        ExecutiveSupervisor es = supervisor(kb);
        try {
            for (int i = 0; i < n; i++) {
                // distinct requests (no duplicates): by, for, service, from, to in a mixed radix of i
                int from = (i / 30) % PLACES.size();
                String to = PLACES.get((from + 1 + (i / 330) % 10) % PLACES.size());
                Ack a = es.submit(new RequestForm(i % 2 == 0 ? "d01" : "n01", SERVICES.get((i / 10) % 3),
                        "p0" + (1 + (i / 2) % 5), PLACES.get(from), to)).join();
                assertTrue(a.accepted(), a.message());
            }
            long goals = kb.goalsAsked();
            long facts = kb.factsWritten();
            long inferences = kb.inferences();
            Set<Long> mine = es.cancellableBy("n01").join();
            assertEquals(n, mine.size(), "a nurse may withdraw every request (service_execution_policy:may_cancel/2)");
            assertEquals(Set.of(), es.cancellableBy("p01").join(), "a patient may withdraw none of the staff's");
            long work = kb.inferences() - inferences;
            return new long[] {kb.goalsAsked() - goals - 2, kb.factsWritten() - facts, work};
        } finally {
            es.shutdown();
        }
    }

    @Test
    void aPanelThatAsksWhyAgainOfTheSamePlanAsksThePolicyBaseOnce() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital-scalable"), KBPlanner.DEFAULT_TIME_LIMIT);
        ExecutiveSupervisor es = supervisor(kb);
        try {
            assertTrue(es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join()
                    .accepted());
            List<kbh.planner.ExplanationStep> first = es.explanation().join();
            long goals = kb.goalsAsked();
            assertEquals(first, es.explanation().join(), "the same plan, the same answer");
            assertEquals(goals, kb.goalsAsked(), "asked again of the same plan, the Policy-Base is not asked");
            es.changeKnowledge(() -> { }).join(); // as a KBA's edit of the facts does
            long edited = kb.goalsAsked();
            es.explanation().join();
            assertTrue(kb.goalsAsked() > edited, "after the knowledge changed, the Policy-Base is asked again");
            assertTrue(es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join()
                    .accepted());
            long before = kb.goalsAsked();
            List<kbh.planner.ExplanationStep> second = es.explanation().join();
            assertTrue(kb.goalsAsked() > before, "a new plan is explained anew");
            assertTrue(second.stream().anyMatch(x -> x.requestIds().contains(2L)), "the doctor's request: " + second);
        } finally {
            es.shutdown();
        }
    }

    @Test
    void askingWhichRequestsAUserMayCancelIsLinearInTheRequests() {
        long[] small = cost(100);
        long[] large = cost(400);
        // two questions each, the nurse's and the patient's: one goal each, the requests as its argument
        assertEquals(small[0], large[0], "goals asked: " + small[0] + " for 100 requests, " + large[0] + " for 400");
        assertEquals(2, small[0], "goals for two questions");
        assertEquals(0, small[1], "no EDB written from Java: the requests travel with the question");
        // Four times the requests, about four times the Prolog work (quadratic would be sixteen times).
        double ratio = (double) large[2] / small[2];
        assertTrue(ratio > 3 && ratio < 6, "inferences " + small[2] + " for 100 requests, " + large[2] + " for 400 ("
                + ratio + "x)");
    }
}
