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
    private final kbh.planner.HandOverPolicy handOvers;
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
        this.handOvers = new kbh.planner.HandOverPolicy(kb);
    }

    /** @return how long a hand-over waits for the receiver's confirmation (handover_policy.P, a port addition) */
    public kbh.planner.HandOverPolicy handOvers() {
        return handOvers;
    }

    /** @return the Task-Procedure Base beside this Policy-Base: the catalogue of services */
    public TaskProcedureBase taskProcedures() {
        return tasks;
    }

    /** @return the Policy-Base's service_start_point, e.g. secretaryDesk, or null when it names none */
    public String startPoint() {
        Map<String, Term> r = kb.once("delivery_execution_policy:service_start_point(S)");
        return r == null ? null : Terms.text(r.get("S"));
    }

    /**
     * @return the visits of the plan of the EDB's objects, in order (delivery_visits/1): the executive plan
     *     the robot drives
     */
    public List<Visit> visits() {
        List<Visit> out = new ArrayList<>();
        Map<String, Term> r = kb.once("delivery_execution_policy:delivery_visits(V)");
        if (r == null) {
            return out;
        }
        for (Term v : Terms.list(r.get("V"))) {
            List<Long> ids = new ArrayList<>();
            for (String person : Terms.strings(v.arg(2))) {
                ids.addAll(objectsFor(person));
            }
            out.add(new Visit(v.arg(1).longValue(), Terms.strings(v.arg(2)), ids));
        }
        return out;
    }

    /** @return why a room is visited more than once, one sentence per such room (visit_notes/1) */
    public List<String> visitNotes() {
        Map<String, Term> r = kb.once("delivery_execution_policy:visit_notes(L)");
        return r == null ? List.of() : Terms.strings(r.get("L"));
    }

    /** @return the ids of the EDB's objects for a person, ascending */
    public List<Long> objectsFor(String person) {
        List<Long> ids = new ArrayList<>();
        for (Term t : Terms.list(kb.once("delivery_execution_policy:objects_for(?, Ids)", Terms.atom(person))
                .get("Ids"))) {
            ids.add(t.longValue());
        }
        return ids;
    }

    /** @return the two tasks of delivering one object of the EDB: take it at the start point, hand it over */
    public List<TaskProcedureBase.Step> objectTasks(long objectId) {
        Map<String, Term> r = kb.once("task_procedure_base:object_tasks(?, T)", Terms.integer(objectId));
        if (r == null) {
            throw new kbh.planner.PolicyException("the Task-Procedure Base has no tasks for object " + objectId
                    + " (object_tasks/2 failed: is its receiver in the person database?)");
        }
        List<TaskProcedureBase.Step> out = new ArrayList<>();
        for (Term t : Terms.list(r.get("T"))) {
            out.add(new TaskProcedureBase.Step(Terms.text(t.arg(1)), Terms.text(t.arg(2))));
        }
        return out;
    }

    /** @return who may enter delivery requests, e.g. the secretary (delivery_execution_policy:requester/1) */
    public List<String> requesters() {
        return Terms.strings(kb.once("findall(U, delivery_execution_policy:requester(U), L)").get("L"));
    }

    /** @return whether a user may request deliveries (delivery_execution_policy:may_request/1) */
    public boolean mayRequest(String user) {
        return kb.holds("delivery_execution_policy:may_request(?)", Terms.atom(user));
    }

    /**
     * @return the objects among these that a user may withdraw (delivery_execution_policy:may_cancel/2), in one
     *     goal with the objects as its facts
     */
    public java.util.Set<Long> mayCancel(String user, List<DeliveryObject> objects) {
        Map<String, Term> r = kb.onceWith("object_facts", "object", 5, objects.stream().map(Facts::of).toList(),
                "findall(I, ( member(I, ?), delivery_execution_policy:may_cancel(?, I) ), L)",
                Terms.integers(objects.stream().map(DeliveryObject::id).toList()), Terms.atom(user));
        return Terms.longs(r.get("L"));
    }

    /**
     * @return how many times one object's task is tried on a round at most (delivery_execution_policy:retry_limit/1),
     *     or the default when the Policy-Base does not say
     */
    public int retryLimit(int byDefault) {
        if (!kb.holds("current_predicate(delivery_execution_policy:retry_limit/1)")) {
            return byDefault;
        }
        Map<String, Term> r = kb.once("delivery_execution_policy:retry_limit(N), integer(N), N >= 1");
        if (r == null) {
            throw new kbh.planner.PolicyException("delivery_execution_policy:retry_limit/1 must give a whole number of"
                    + " attempts from 1");
        }
        return r.get("N").intValue();
    }

    /** @return whether the person can take an object now (delivery_execution_policy:can_receive/1) */
    public boolean canReceive(String person) {
        return kb.holds("delivery_execution_policy:can_receive(?)", Terms.atom(person));
    }

    /** @return confidential, urgent or regular, as the policy sees an object of the EDB */
    public String objectKind(long objectId) {
        Map<String, Term> r = kb.once("delivery_execution_policy:object_kind(?, K)", Terms.integer(objectId));
        return r == null ? "regular" : Terms.text(r.get("K"));
    }

    /** @return what to do when a delivery of this kind failed at this attempt (failure_action/3) */
    public String failureAction(String kind, int attempt) {
        return Terms.text(kb.once("delivery_execution_policy:failure_action(?, ?, A)", Terms.atom(kind),
                Terms.integer(attempt)).get("A"));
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
        Map<String, Term> persons = kb.once("plan_obj_delivery:delivery_list(P)");
        Map<String, Term> rooms = kb.once("plan_obj_delivery:delivery_location(L)");
        if (persons == null || rooms == null) {
            return DeliveryPlan.refused(
                    "The Policy-Base found no delivery plan for this request.", confidential);
        }
        List<Long> locations = new ArrayList<>();
        for (Term t : Terms.list(rooms.get("L"))) {
            locations.add(t.longValue());
        }
        lastGoodPlan = new DeliveryPlan(true, Terms.strings(persons.get("P")), locations, visits(),
                visitNotes(), null, confidential);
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
