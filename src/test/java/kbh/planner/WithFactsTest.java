package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import kbh.util.KbhHome;
import org.jpl7.Term;
import org.junit.jupiter.api.Test;

/**
 * The facts of one question travel with it (kbh_java:kbh_with_facts/4): the goal sees them, and the EDB has the
 * facts it had before afterwards, whether the goal succeeded, failed or raised an error.
 */
class WithFactsTest {
    private static Term request(long id, String by) {
        return Facts.of(new kbh.planner.hospital.ServiceRequest(id, "provideInfo", by, "p02", "femaleWard", "maleWard"));
    }

    private static long count(KBPlanner kb) {
        return kb.once("aggregate_all(count, service_request_facts:service_request(_,_,_,_,_,_), N)").get("N")
                .longValue();
    }

    @Test
    void aQuestionsFactsAreSeenByItAndGoneAfterIt() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        kb.replaceFacts("service_request_facts", "service_request", 6, List.of(request(1, "n01")));
        String countGoal = "aggregate_all(count, service_request_facts:service_request(_,_,_,_,_,_), N)";
        List<Term> two = List.of(request(2, "d01"), request(3, "n01"));
        assertEquals(2, kb.onceWith("service_request_facts", "service_request", 6, two, countGoal).get("N")
                .longValue());
        assertEquals(1, count(kb), "put back after a goal that succeeded");
        assertEquals(null, kb.onceWith("service_request_facts", "service_request", 6, two, "fail"));
        assertEquals(1, count(kb), "put back after a goal that failed");
        assertThrows(PolicyException.class, () -> kb.onceWith("service_request_facts", "service_request", 6, two,
                "atom_length(_, _)"));
        assertEquals(1, count(kb), "put back after a goal that raised an error");
    }
}
