package kbh.planner.hospital;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import kbh.planner.Facts;
import kbh.planner.KBPlanner;
import kbh.planner.TaskProcedureBase;
import kbh.planner.Terms;
import org.jpl7.Term;

/**
 * Strategic and Executive planning of the hospital patient-care services
 * (section 5.3): requests ordered by the user priority policy, then turned
 * into location ids. Owns the dynamic EDB of service requests, which changes
 * as requests arrive and complete; re-planning is asking again.
 */
public final class HospitalPlanner {
    private final KBPlanner kb;
    private final TaskProcedureBase tasks;
    private List<ServiceRequest> requests = List.of();
    private ServicePlan lastGoodPlan;

    /**
     * @param kb a KB Planner loaded with a hospital Policy-Base
     * @throws PolicyLoadException when the Policy-Base lacks a predicate KBH calls
     */
    public HospitalPlanner(KBPlanner kb) {
        this.kb = kb;
        kbh.planner.PolicyContract.check(kb, kbh.planner.PolicyContract.HOSPITAL);
        this.tasks = new TaskProcedureBase(kb);
    }

    /** @return the Task-Procedure Base beside this Policy-Base: the catalogue of services */
    public TaskProcedureBase taskProcedures() {
        return tasks;
    }

    /**
     * @return the Policy-Base's explanation of the plan of the EDB's requests, a step per request
     *     (explain_plan:explanation/1), or its lines, each about no one request, from a folder without it
     */
    public List<kbh.planner.ExplanationStep> explanation() {
        if (!kb.holds("current_predicate(explain_plan:explanation/1)")) {
            return explain().stream().map(kbh.planner.ExplanationStep::line).toList();
        }
        Map<String, Term> r = kb.once("explain_plan:explanation(S)");
        List<kbh.planner.ExplanationStep> out = new ArrayList<>();
        for (Term t : r == null ? List.<Term>of() : Terms.list(r.get("S"))) {
            out.add(kbh.planner.ExplanationStep.of(t.arg(1).longValue(), Terms.text(t.arg(2))));
        }
        return out;
    }

    /** @return the Policy-Base's explanation of the plan of the EDB's requests, one line per step */
    public List<String> explain() {
        Map<String, Term> r = kb.once("explain_plan:explain_plan(L)");
        return r == null ? List.of() : Terms.strings(r.get("L"));
    }

    /** @return the underlying KB Planner */
    public KBPlanner kb() {
        return kb;
    }

    /** Replaces the dynamic EDB of outstanding requests. */
    public void setRequests(List<ServiceRequest> requests) {
        this.requests = List.copyOf(requests);
        kb.replaceFacts("service_request_facts", "service_request", 6,
                this.requests.stream().map(Facts::of).toList());
    }

    /** Takes as outstanding the requests the Policy-Base's own service_request_facts.P holds. */
    public void adoptBundledRequests() {
        Map<String, Term> r = kb.once(
                "findall(r(A,B,C,D,E,F), service_request_facts:service_request(A,B,C,D,E,F), L)");
        List<ServiceRequest> found = new ArrayList<>();
        for (Term t : Terms.list(r.get("L"))) {
            found.add(Facts.request(t));
        }
        requests = List.copyOf(found);
    }

    /** @return the outstanding requests now in the EDB */
    public List<ServiceRequest> requests() {
        return requests;
    }

    /** Replaces the user database (static EDB). */
    public void setUsers(List<HospitalUser> users) {
        kb.replaceFacts("user_facts", "user", 5, users.stream().map(Facts::of).toList());
    }

    /** @return true when the Policy-Base keeps the hospital's attendance (attendance:absent/1) */
    public boolean keepsAttendance() {
        return kb.holds("current_predicate(attendance:absent/1)");
    }

    /** Replaces who has left the hospital for now (attendance:absent/1); call only when {@link #keepsAttendance()}. */
    public void setAbsent(java.util.Collection<String> userIds) {
        kb.replaceFacts("attendance", "absent", 1, userIds.stream()
                .map(id -> (Term) new org.jpl7.Compound("absent", new Term[] {Terms.atom(id)})).toList());
    }

    /** @return who has left the hospital for now, as the Policy-Base has it (none when it keeps no attendance) */
    public List<String> absent() {
        if (!keepsAttendance()) {
            return List.of();
        }
        return Terms.strings(kb.once("findall(U, attendance:absent(U), L)").get("L"));
    }

    /** @return the users the Policy-Base knows */
    public List<HospitalUser> users() {
        Map<String, Term> r = kb.once("findall(user(A,B,C,D,E), user_facts:user(A,B,C,D,E), L)");
        List<HospitalUser> out = new ArrayList<>();
        for (Term t : Terms.list(r.get("L"))) {
            out.add(Facts.user(t));
        }
        return out;
    }

    /** @return the user's rank by the priority policy (user_priority_policy:user_rank/2), or -1 when unranked */
    public int rank(String userId) {
        Map<String, Term> r = kb.once("user_priority_policy:user_rank(?, K)", Terms.atom(userId));
        return r == null ? -1 : r.get("K").intValue();
    }

    /** @return the services the user may request (service_execution_policy:may_request/2) */
    public List<String> mayRequest(String userId) {
        return Terms.strings(kb.once("findall(S, service_execution_policy:may_request(?, S), L)", Terms.atom(userId))
                .get("L"));
    }

    /** @return the location names the Policy-Base knows */
    public List<String> locations() {
        return Terms.strings(kb.once("findall(N, location_facts:location(N), L)").get("L"));
    }

    /** @return the location id of a symbolic location name, or -1 when the Policy-Base has none */
    public long locationId(String name) {
        Map<String, Term> r = kb.once("location_name2id:location_id(?, Id)", Terms.atom(name));
        return r == null ? -1 : r.get("Id").longValue();
    }

    /** @return why the Policy-Base refuses a request now in the EDB, or null when it is valid */
    public String invalidReason(long requestId) {
        Map<String, Term> r = kb.once("sorted_service_request:invalid_request(?, Why),"
                + " sorted_service_request:reason_text(Why, Text)", Terms.integer(requestId));
        return r == null ? null : Terms.text(r.get("Text"));
    }

    /**
     * Plans the outstanding requests.
     *
     * @return the schedule; requests refused by the Policy-Base are listed with their reasons
     */
    public ServicePlan plan() {
        List<String> refused = new ArrayList<>();
        for (ServiceRequest req : requests) {
            String why = invalidReason(req.id());
            if (why != null) {
                refused.add(req.id() + ": " + why);
            }
        }
        Map<String, Term> order = kb.once("sorted_service_request:sorted_service_request(Ids)");
        Map<String, Term> locs = kb.once("service_plan:service_plan(Locs)");
        List<Long> ids = new ArrayList<>();
        List<Long> locations = new ArrayList<>();
        if (order != null) {
            for (Term t : Terms.list(order.get("Ids"))) {
                ids.add(t.longValue());
            }
        }
        if (locs != null) {
            for (Term t : Terms.list(locs.get("Locs"))) {
                locations.add(t.longValue());
            }
        }
        lastGoodPlan = new ServicePlan(ids, locations, refused);
        return lastGoodPlan;
    }

    /** @return the last plan computed, or null */
    public ServicePlan lastGoodPlan() {
        return lastGoodPlan;
    }
}
