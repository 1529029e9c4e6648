package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.jpl7.Term;

/**
 * The KB Planner's side of the hospital planner benchmark: the two goals the hospital planner asks to plan
 * (sorted_service_request/1, service_plan/1), their answers as Java lists, and a count of the requests the
 * Policy-Base refuses, so that the benchmark itself holds no Prolog.
 */
public final class HospitalProbe {
    private final KBPlanner kb;

    /** @param kb a KB Planner loaded with a hospital Policy-Base */
    public HospitalProbe(KBPlanner kb) {
        this.kb = kb;
    }

    /** @return the request ids in service order (sorted_service_request/1), or null when the goal fails */
    public List<Long> sortedRequests() {
        return longs(kb.once("sorted_service_request:sorted_service_request(L)"));
    }

    /** @return the location ids of the plan (service_plan/1), or null when the goal fails */
    public List<Long> servicePlan() {
        return longs(kb.once("service_plan:service_plan(L)"));
    }

    /** @return how many (request, reason) pairs invalid_request/2 gives on the EDB */
    public int refusals() {
        return kb.once("aggregate_all(count, sorted_service_request:invalid_request(_, _), N)").get("N").intValue();
    }

    /** Collects Prolog's garbage, so that a measurement does not pay for the one before. */
    public void collectGarbage() {
        kb.once("garbage_collect");
    }

    private static List<Long> longs(Map<String, Term> answer) {
        if (answer == null) {
            return null;
        }
        List<Long> out = new ArrayList<>();
        for (Term t : Terms.list(answer.get("L"))) {
            out.add(t.longValue());
        }
        return out;
    }
}
