package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import org.jpl7.Term;
import org.junit.jupiter.api.Test;

/**
 * The KB Planner's time limit (kbh_java:kbh_call_with_time_limit/2, a watchdog thread instead of an alarm per
 * query): a looping goal is stopped, every goal that ends in time gets its answer, and a stop meant for one query
 * never reaches the next one. Checks answers only, not how long anything took.
 */
class WatchdogTimeLimitTest {
    @Test
    void loopsAreStoppedAndNoStopReachesTheNextQuery() {
        KBPlanner kb = new KBPlanner(Path.of("src/main/prolog/office"), Duration.ofMillis(30));
        for (int i = 0; i < 20; i++) {
            assertThrows(PlannerTimeoutException.class, () -> kb.once("repeat, fail"));
            // Right after a stop, and across many short queries (one may start while the watchdog signals).
            for (int j = 0; j < 200; j++) {
                Map<String, Term> r = kb.once("X is ? + 1", new org.jpl7.Integer(j));
                assertNotNull(r, "query " + j + " after stop " + i);
                assertEquals(j + 1, r.get("X").intValue());
            }
        }
        // A longer goal under a longer limit gets its answer.
        KBPlanner longer = new KBPlanner(Path.of("src/main/prolog/office"), Duration.ofSeconds(5));
        assertNotNull(longer.once("numlist(1, 300000, L), sum_list(L, S), S > 0"));
        // Nested limits: the inner, tighter one stops the goal; the outer query then ends normally.
        assertEquals("inner", longer.once("catch(kbh_java:kbh_call_with_time_limit(0.03, (repeat, fail)),"
                + " time_limit_exceeded, W = inner)").get("W").name());
        // A limit of zero or less stops at once, as call_with_time_limit/2's does.
        assertNotNull(longer.once("catch(kbh_java:kbh_call_with_time_limit(0, true), time_limit_exceeded, true)"));
    }
}
