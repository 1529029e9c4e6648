package kbh.planner.office;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import kbh.planner.Facts;
import kbh.planner.KBPlanner;
import kbh.planner.TaskProcedureBase;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.Terms;
import org.jpl7.Term;

/**
 * Strategic and Executive planning of the office object-delivery service
 * (section 5.2): is the request valid, who is served in what order
 * (confidential, then urgent by seniority, then regular by distance), and
 * which rooms the robot visits. The answers come from the Policy-Base
 * modules; this class only moves facts in and answers out.
 */
public final class OfficePlanner {
    private final KBPlanner kb;
    private final TaskProcedureBase tasks;
    private List<DeliveryObject> objects = List.of();
    private DeliveryPlan lastGoodPlan;

    /**
     * @param kb a KB Planner loaded with an office Policy-Base
     * @throws PolicyLoadException when the Policy-Base lacks a predicate KBH calls
     */
    public OfficePlanner(KBPlanner kb) {
        this.kb = kb;
        kbh.planner.PolicyContract.check(kb, kbh.planner.PolicyContract.OFFICE);
        this.tasks = new TaskProcedureBase(kb);
    }

    /** @return the Task-Procedure Base beside this Policy-Base: the catalogue of services */
    public TaskProcedureBase taskProcedures() {
        return tasks;
    }

    /**
     * @return the visits of the plan of the EDB's objects, in order (delivery_visits/1): the executive plan
     *     the robot drives
     */
    public List<Visit> visits() {
        Map<String, Term> r = kb.once("(delivery_execution_policy:delivery_visits(V) -> true ; V = []), " + VISIT_OBJECTS);
        return visitsOf(r.get("V"), r.get("IdLists"));
    }

    /**
     * The object ids of every visit, asked in the same goal as the visits (its variables named apart from the
     * plan goal's): one question, not one per person (a plan of 900 receivers asked 900 times, 0.1 s of a cold
     * start; docs/performance.md, "Start-up").
     */
    private static final String VISIT_OBJECTS = "findall(Ids, (member(visit(_, Ps), V), findall(I, (member(Q, Ps),"
            + " delivery_execution_policy:objects_for(Q, Is), member(I, Is)), Ids)), IdLists)";

    private static List<Visit> visitsOf(Term visits, Term ids) {
        List<Visit> out = new ArrayList<>();
        List<Term> idLists = Terms.list(ids);
        List<Term> vs = Terms.list(visits);
        for (int i = 0; i < vs.size(); i++) {
            List<Long> objectIds = new ArrayList<>();
            for (Term t : Terms.list(idLists.get(i))) {
                objectIds.add(t.longValue());
            }
            out.add(new Visit(vs.get(i).arg(1).longValue(), Terms.strings(vs.get(i).arg(2)), objectIds));
        }
        return out;
    }

    /** @return the Policy-Base's explanation of the plan of the EDB's objects, one line per step */
    public List<String> explain() {
        Map<String, Term> r = kb.once("explain_plan:explain_plan(L)");
        return r == null ? List.of() : Terms.strings(r.get("L"));
    }

    /** @return the underlying KB Planner */
    public KBPlanner kb() {
        return kb;
    }

    /** Replaces the dynamic EDB of objects to deliver. */
    public void setObjects(List<DeliveryObject> objects) {
        this.objects = List.copyOf(objects);
        kb.replaceFacts("object_facts", "object", 5, this.objects.stream().map(Facts::of).toList());
    }

    /** Takes as the request the objects the Policy-Base's own object_facts.P holds. */
    public void adoptBundledObjects() {
        Map<String, Term> r = kb.once("findall(object(A,B,C,D,E), object_facts:object(A,B,C,D,E), L)");
        List<DeliveryObject> found = new ArrayList<>();
        for (Term t : Terms.list(r.get("L"))) {
            found.add(Facts.object(t));
        }
        objects = List.copyOf(found);
    }

    /** @return the objects now in the dynamic EDB */
    public List<DeliveryObject> objects() {
        return objects;
    }

    /** Replaces the person database (static EDB) with the given persons. */
    public void setPersons(List<Person> persons) {
        kb.replaceFacts("person_facts", "person", 6, persons.stream().map(Facts::of).toList());
    }

    /** Replaces the rooms of the delivery service. */
    public void setRooms(List<Long> rooms) {
        kb.replaceFacts("room_facts", "room", 1,
                rooms.stream().map(r -> (Term) new org.jpl7.Compound("room", new Term[] {Terms.integer(r)})).toList());
    }

    /** @return the persons the Policy-Base knows, in its order */
    public List<Person> persons() {
        Map<String, Term> r = kb.once("findall(person(A,B,C,D,E,F), person_facts:person(A,B,C,D,E,F), L)");
        List<Person> out = new ArrayList<>();
        for (Term t : Terms.list(r.get("L"))) {
            out.add(Facts.person(t));
        }
        return out;
    }

    /**
     * Plans the delivery of the objects now in the EDB.
     *
     * @return the plan, or a refusal with its reason
     * @throws PlannerTimeoutException when a policy runs too long (the last good plan stays)
     */
    public DeliveryPlan plan() {
        List<String> confidential = confidentialReceivers();
        String refusal = refusal();
        if (refusal != null) {
            return DeliveryPlan.refused(refusal, confidential);
        }
        // The whole plan in one goal: each crossing into Prolog costs a hand-over between threads.
        Map<String, Term> r = kb.once("plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L),"
                + " (delivery_execution_policy:delivery_visits(V) -> true ; V = []), " + VISIT_OBJECTS + ","
                + " delivery_execution_policy:visit_notes(N)");
        if (r == null) {
            return DeliveryPlan.refused(
                    "The Policy-Base found no delivery plan for this request.", confidential);
        }
        List<Long> locations = new ArrayList<>();
        for (Term t : Terms.list(r.get("L"))) {
            locations.add(t.longValue());
        }
        lastGoodPlan = new DeliveryPlan(true, Terms.strings(r.get("P")), locations, visitsOf(r.get("V"), r.get("IdLists")),
                Terms.strings(r.get("N")), null, confidential);
        return lastGoodPlan;
    }

    /**
     * @return why the Policy-Base cannot plan the EDB's objects, in its words (plan_refusal/1, refusal_text/2),
     *     or null when it can
     */
    public String refusal() {
        Map<String, Term> r = kb.once("delivery_execution_policy:plan_refusal(R), delivery_execution_policy:refusal_text(R, T)");
        return r == null ? null : Terms.text(r.get("T"));
    }

    /** @return the last plan that was valid, or null */
    public DeliveryPlan lastGoodPlan() {
        return lastGoodPlan;
    }

    /** @return the distinct receivers of confidential objects, as the policy computes them */
    public List<String> confidentialReceivers() {
        Map<String, Term> r = kb.once("policy_confid_delivery:confid_rcvr_set(L)");
        return r == null ? List.of() : Terms.strings(r.get("L"));
    }


}
