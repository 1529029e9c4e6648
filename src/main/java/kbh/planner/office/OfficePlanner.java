package kbh.planner.office;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import kbh.planner.KBPlanner;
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
    private List<DeliveryObject> objects = List.of();
    private DeliveryPlan lastGoodPlan;

    /**
     * @param kb a KB Planner loaded with an office Policy-Base
     * @throws PolicyLoadException when the Policy-Base lacks a predicate KBH calls
     */
    public OfficePlanner(KBPlanner kb) {
        this.kb = kb;
        kbh.planner.PolicyContract.check(kb, kbh.planner.PolicyContract.OFFICE);
    }

    /** @return the underlying KB Planner */
    public KBPlanner kb() {
        return kb;
    }

    /** Replaces the dynamic EDB of objects to deliver. */
    public void setObjects(List<DeliveryObject> objects) {
        this.objects = List.copyOf(objects);
        kb.replaceFacts("object_facts", "object", 5, this.objects.stream().map(DeliveryObject::toFact).toList());
    }

    /** Takes as the request the objects the Policy-Base's own object_facts.P holds. */
    public void adoptBundledObjects() {
        Map<String, Term> r = kb.once("findall(object(A,B,C,D,E), object_facts:object(A,B,C,D,E), L)");
        List<DeliveryObject> found = new ArrayList<>();
        for (Term t : Terms.list(r.get("L"))) {
            found.add(new DeliveryObject(t.arg(1).longValue(), Terms.text(t.arg(2)), Terms.text(t.arg(3)),
                    t.arg(4).intValue() == 1, t.arg(5).intValue() == 1));
        }
        objects = List.copyOf(found);
    }

    /** @return the objects now in the dynamic EDB */
    public List<DeliveryObject> objects() {
        return objects;
    }

    /** Replaces the person database (static EDB) with the given persons. */
    public void setPersons(List<Person> persons) {
        kb.replaceFacts("person_facts", "person", 6, persons.stream().map(Person::toFact).toList());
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
            out.add(Person.fromFact(t));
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
        Map<String, Term> valid = kb.once("policy_confid_delivery:confid_delivery(Ans)");
        if (valid == null || !Terms.text(valid.get("Ans")).equals("Valid")) {
            return new DeliveryPlan(false, List.of(), List.of(),
                    "Too many confidential receivers: " + confidential.toString().replace(" ", "")
                            + ". Please select only one receiver for your request.",
                    confidential);
        }
        List<String> unknown = unknownReceivers();
        if (!unknown.isEmpty()) {
            return new DeliveryPlan(false, List.of(), List.of(), "Unknown receiver(s): " + String.join(", ", unknown)
                    + ". The person database knows: " + String.join(", ", personIds()), confidential);
        }
        Map<String, Term> unranked = kb.once("findall(R-D, plan_obj_delivery:unranked_receiver(R, D), L)");
        List<Term> noRank = unranked == null ? List.of() : Terms.list(unranked.get("L"));
        if (!noRank.isEmpty()) {
            List<String> who = new ArrayList<>();
            for (Term t : noRank) {
                who.add(Terms.text(t.arg(1)) + " ('" + Terms.text(t.arg(2)) + "')");
            }
            return new DeliveryPlan(false, List.of(), List.of(), "The seniority policy has no rank for the designation of "
                    + String.join(", ", who) + ", so urgent objects cannot be ordered; add a rank rule to senior.P"
                    + " or correct the person database.", confidential);
        }
        if (objects.isEmpty()) {
            return new DeliveryPlan(false, List.of(), List.of(), "Nothing to deliver: the request holds no objects.",
                    confidential);
        }
        Map<String, Term> persons = kb.once("plan_obj_delivery:delivery_list(P)");
        Map<String, Term> rooms = kb.once("plan_obj_delivery:delivery_location(L)");
        if (persons == null || rooms == null) {
            return new DeliveryPlan(false, List.of(), List.of(),
                    "The Policy-Base found no delivery plan for this request.", confidential);
        }
        List<Long> locations = new ArrayList<>();
        for (Term t : Terms.list(rooms.get("L"))) {
            locations.add(t.longValue());
        }
        lastGoodPlan = new DeliveryPlan(true, Terms.strings(persons.get("P")), locations, null, confidential);
        return lastGoodPlan;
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

    private List<String> personIds() {
        return persons().stream().map(Person::id).toList();
    }

    private List<String> unknownReceivers() {
        List<String> known = personIds();
        Set<String> unknown = new LinkedHashSet<>();
        for (DeliveryObject o : objects) {
            if (!known.contains(o.receiver())) {
                unknown.add(o.receiver() + " (object " + o.id() + ")");
            }
        }
        return new ArrayList<>(unknown);
    }
}
