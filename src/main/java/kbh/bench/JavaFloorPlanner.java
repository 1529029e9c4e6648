package kbh.bench;

import kbh.planner.PolicySet;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.Person;

/**
 * The three office delivery policies written directly in Java: the floor the
 * Policy-Base is compared with in the planner benchmark. Same answers as the
 * Policy-Base on known receivers whose designation is one of senior.P's four:
 * receiver sets in Prolog's standard order (setof), urgent receivers sorted
 * stably by rank then employment start (senior.P's "first come, first
 * served" for ties), regular receivers sorted stably by room number
 * (distance_nearer.P), concatenated with the first occurrence kept.
 */
public final class JavaFloorPlanner {
    private final Map<String, Person> byId = new HashMap<>();
    private final List<DeliveryObject> objects;

    /** Indexes the static EDB once, as SWI-Prolog's first-argument index does. */
    public JavaFloorPlanner(OfficeKb kb) {
        for (Person p : kb.persons()) {
            byId.putIfAbsent(p.id(), p);
        }
        this.objects = kb.objects();
    }

    /** A plan: receivers in order and rooms in order, each once. */
    public record Plan(List<String> persons, List<Long> locations) {
    }

    /** @return true when at most one person receives confidential objects */
    public boolean confidValid() {
        return confidReceivers().size() <= 1;
    }

    /** @return the distinct confidential receivers, sorted */
    public TreeSet<String> confidReceivers() {
        TreeSet<String> s = new TreeSet<>();
        for (DeliveryObject o : objects) {
            if (o.confidential()) {
                s.add(o.receiver());
            }
        }
        return s;
    }

    /** @return receivers of urgent objects, most senior first */
    public List<String> urgentList() {
        TreeSet<String> s = new TreeSet<>();
        for (DeliveryObject o : objects) {
            if (o.urgent()) {
                s.add(o.receiver());
            }
        }
        List<String> l = new ArrayList<>(s);
        l.sort(Comparator.comparingInt((String id) -> rank(byId.get(id)))
                .thenComparingLong(id -> byId.get(id).employmentStart()));
        return l;
    }

    /** @return receivers of non-urgent objects, lowest room number first */
    public List<String> regularList() {
        TreeSet<String> s = new TreeSet<>();
        for (DeliveryObject o : objects) {
            if (!o.urgent()) {
                s.add(o.receiver());
            }
        }
        List<String> l = new ArrayList<>(s);
        l.sort(Comparator.comparingLong(id -> byId.get(id).room()));
        return l;
    }

    /** @return the full plan, as plan_obj_delivery:delivery_list/1 and delivery_location/1 */
    public Plan plan() {
        LinkedHashSet<String> order = new LinkedHashSet<>();
        TreeSet<String> confid = confidReceivers();
        if (confid.size() <= 1) {
            order.addAll(confid);
        }
        order.addAll(urgentList());
        order.addAll(regularList());
        List<String> persons = new ArrayList<>();
        LinkedHashSet<Long> rooms = new LinkedHashSet<>();
        for (String id : order) {
            Person p = byId.get(id);
            if (p != null) {
                persons.add(id);
                rooms.add(p.room());
            }
        }
        return new Plan(persons, new ArrayList<>(rooms));
    }

    /**
     * Runs one policy set, for timing.
     *
     * @return a number derived from the answer, so the work cannot be optimised away
     */
    public int run(PolicySet set) {
        return switch (set) {
            case CONFID -> confidValid() ? 1 : 0;
            case CONFID_URGENT -> (confidValid() ? 1 : 0) + urgentList().size();
            case ALL -> {
                Plan p = plan();
                yield p.persons().size() + p.locations().size();
            }
        };
    }

    private static int rank(Person p) {
        int i = OfficeKb.DESIGNATIONS.indexOf(p.designation());
        if (i < 0) {
            throw new IllegalArgumentException("no rank for designation " + p.designation() + " of " + p.id());
        }
        return i + 1;
    }
}
