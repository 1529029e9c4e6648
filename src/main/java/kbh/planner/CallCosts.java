package kbh.planner;

import java.util.Map;
import org.jpl7.Query;
import org.jpl7.Term;

/**
 * What one question to the Policy-Base costs, part by part, for {@code kbh bench calls}: the hand-off to the one
 * Prolog thread and back, JPL's query on that thread, the goal inside Prolog, and the KB Planner's whole path (its
 * deadline, JPL's conversion of the answer). Each figure is microseconds a call, averaged over many calls in a row.
 */
public final class CallCosts {
    /** The office's delivery list: a small plan's goal (the folder's own facts: the bundled office's five objects). */
    private static final String PLAN = "plan_obj_delivery:delivery_list(P)";

    private final KBPlanner kb;
    private final PrologEngine engine;

    /** @param kb a KB Planner loaded with an office Policy-Base, its EDB as the folder has it */
    public CallCosts(KBPlanner kb) {
        this.kb = kb;
        this.engine = PrologEngine.get();
        if (kb.once(PLAN) == null) {
            throw new PolicyException("the Policy-Base in " + kb.policyDir() + " has no delivery list for its objects:"
                    + " kbh bench calls needs an office folder");
        }
    }

    /** @return µs a call of handing nothing to the Prolog thread and back: the floor of every question */
    public double handOff(int calls) {
        long t0 = System.nanoTime();
        for (int i = 0; i < calls; i++) {
            engine.call(() -> null);
        }
        return micros(System.nanoTime() - t0, calls);
    }

    /** @return µs a call of JPL's query of {@code true} on the Prolog thread, without the hand-off */
    public double jplTrue(int calls) {
        return engine.call(() -> {
            long t0 = System.nanoTime();
            for (int i = 0; i < calls; i++) {
                new Query("true").hasSolution();
            }
            return micros(System.nanoTime() - t0, calls);
        });
    }

    /** @return µs a call of the KB Planner's question {@code true}: the hand-off, the deadline, JPL */
    public double plannerTrue(int calls) {
        long t0 = System.nanoTime();
        for (int i = 0; i < calls; i++) {
            kb.once("true");
        }
        return micros(System.nanoTime() - t0, calls);
    }

    /** @return µs a call of the small plan through the KB Planner, its answer converted by JPL */
    public double plannerPlan(int calls) {
        long t0 = System.nanoTime();
        for (int i = 0; i < calls; i++) {
            kb.once(PLAN);
        }
        return micros(System.nanoTime() - t0, calls);
    }

    /** Goals timed inside Prolog, in a loop of calls, on the Prolog thread. */
    public enum Inside {
        /** {@code true} */
        TRUE("true"),
        /** the small plan */
        PLAN(CallCosts.PLAN),
        /** {@code true} under library(time)'s {@code call_with_time_limit/2}, which KBH used until 2026-12-15 */
        TIME_LIMIT("call_with_time_limit(60, true)"),
        /** {@code true} under KBH's deadline ({@code kbh_java:kbh_call_with_time_limit/2}, the watchdog's) */
        KBH_DEADLINE("kbh_java:kbh_call_with_time_limit(60, true)");

        private final String goal;

        Inside(String goal) {
            this.goal = goal;
        }
    }

    /** @return µs a call of the goal timed by Prolog's clock in a loop inside Prolog */
    public double inside(Inside which, int calls) {
        Map<String, Term> r = kb.once("get_time(T0), \\+ (between(1, ?, _), \\+ \\+ (" + which.goal + "), fail),"
                + " get_time(T1), S is T1 - T0", new org.jpl7.Integer(calls));
        return r.get("S").doubleValue() * 1e6 / calls;
    }

    private static double micros(long nanos, int calls) {
        return nanos / 1000.0 / calls;
    }
}
