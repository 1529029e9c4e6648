package kbh.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.Person;

/**
 * A generated office knowledge base for the planner benchmark (thesis section 5.4):
 * the static EDB (persons, rooms) and the dynamic EDB (delivery objects).
 *
 * @param persons person/6 facts, ids {@code s00001...} (id order is unrelated to seniority)
 * @param objects object/5 facts; at most one confidential receiver, so the request is valid
 * @param rooms room/1 facts
 */
public record OfficeKb(List<Person> persons, List<DeliveryObject> objects, List<Long> rooms) {
    /** The four designations of senior.P, highest rank first. */
    public static final List<String> DESIGNATIONS =
            List.of("Project Manager", "Director", "Sr. Res. Scientist", "Res. Scientist");
    private static final double[] DESIGNATION_SHARE = {0.05, 0.10, 0.30, 0.55};
    private static final List<String> CATEGORIES = List.of("Mail", "Fax", "Report", "Parcel");
    /** Share of objects that are confidential (all to the one confidential receiver). */
    static final double CONFIDENTIAL_SHARE = 0.10;
    /** Share of the other objects that are urgent. */
    static final double URGENT_SHARE = 0.30;

    /** @return the EDB size as the thesis counts it: object + person + room facts */
    public int edbSize() {
        return persons.size() + objects.size() + rooms.size();
    }

    /**
     * Generates a knowledge base; the same arguments always give the same facts.
     *
     * @param persons number of person facts
     * @param objects number of object facts
     * @param rooms number of rooms (8406, 8408, ... as the thesis's office)
     * @param seed the benchmark's seed
     */
    public static OfficeKb generate(int persons, int objects, int rooms, long seed) {
        if (persons < 1 || objects < 0 || rooms < 1) {
            throw new IllegalArgumentException("need persons >= 1, objects >= 0, rooms >= 1");
        }
        Random rnd = new Random(seed * 1_000_003L + persons * 7919L + objects * 31L + rooms);
        List<Long> roomList = new ArrayList<>();
        for (int i = 0; i < rooms; i++) {
            roomList.add(8406L + 2L * i);
        }
        List<Person> people = new ArrayList<>();
        for (int i = 1; i <= persons; i++) {
            String id = String.format("s%05d", i);
            int year = 1975 + rnd.nextInt(34); // 1975..2008, before the thesis
            int month = 1 + rnd.nextInt(12);
            people.add(new Person(id, "Staff " + i, designation(rnd.nextDouble()), year * 100L + month,
                    roomList.get(rnd.nextInt(rooms)), "Present"));
        }
        String confidentialReceiver = people.get(rnd.nextInt(persons)).id();
        List<DeliveryObject> objs = new ArrayList<>();
        for (int i = 1; i <= objects; i++) {
            String category = CATEGORIES.get(rnd.nextInt(CATEGORIES.size()));
            // The first object is always confidential so that every request exercises the policy.
            if (i == 1 || rnd.nextDouble() < CONFIDENTIAL_SHARE) {
                objs.add(new DeliveryObject(i, category, confidentialReceiver, true, false));
            } else {
                String rcvr = people.get(rnd.nextInt(persons)).id();
                objs.add(new DeliveryObject(i, category, rcvr, false, rnd.nextDouble() < URGENT_SHARE));
            }
        }
        return new OfficeKb(List.copyOf(people), List.copyOf(objs), List.copyOf(roomList));
    }

    private static String designation(double u) {
        double acc = 0;
        for (int i = 0; i < DESIGNATION_SHARE.length; i++) {
            acc += DESIGNATION_SHARE[i];
            if (u < acc) {
                return DESIGNATIONS.get(i);
            }
        }
        return DESIGNATIONS.get(DESIGNATIONS.size() - 1);
    }

    /** @return the facts in Prolog syntax, one per line (read by the swipl driver) */
    public String toPrologFacts() {
        StringBuilder sb = new StringBuilder(64 * (persons.size() + objects.size() + rooms.size()));
        for (Person p : persons) {
            sb.append("person(").append(q(p.id())).append(',').append(q(p.name())).append(',')
                    .append(q(p.designation())).append(',').append(p.employmentStart()).append(',').append(p.room())
                    .append(',').append(q(p.attendance())).append(").\n");
        }
        for (DeliveryObject o : objects) {
            sb.append("object(").append(o.id()).append(',').append(q(o.category())).append(',')
                    .append(q(o.receiver())).append(',').append(o.confidential() ? 1 : 0).append(',')
                    .append(o.urgent() ? 1 : 0).append(").\n");
        }
        for (long r : rooms) {
            sb.append("room(").append(r).append(").\n");
        }
        return sb.toString();
    }

    static String q(String atom) {
        return "'" + atom.replace("\\", "\\\\").replace("'", "\\'") + "'";
    }
}
