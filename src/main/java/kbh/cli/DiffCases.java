package kbh.cli;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Random;
import java.util.function.Function;
import kbh.planner.hospital.ServiceRequest;
import kbh.planner.office.DeliveryObject;

/**
 * The random request sets of {@code kbh diff}, made in the parent from one seed so that both folders plan the same
 * ones, and the same seed always gives the same sets. Like the bench generators' (kbh.bench.HospitalKb, OfficeKb)
 * they are built for ties: few people and places per set, so that many requests share a rank, a room or a
 * seniority and only the tie-breaking rules order them; a request now and then repeats an earlier one; and nothing
 * keeps a request valid, so the policies refuse some (a patient asking for medicine, a request for oneself, from a
 * place to itself, two confidential receivers, an empty set). People, services, places and categories are the
 * union of what the two folders know: someone only one folder knows is refused by the other, a difference.
 */
final class DiffCases {
    /** At most this many people (and hospital places) in one set, and at least two: few, for ties. */
    private static final int FEW = 4;
    /** At most this many requests or objects in one set. */
    private static final int MOST = 8;
    /** Share of requests or objects that repeat an earlier one of the set (under a new id). */
    private static final double REPEAT = 0.2;
    /** Share of hospital requests from a place to itself (refused: the robot would not move). */
    private static final double SAME_PLACE = 0.1;
    private static final double CONFIDENTIAL = 0.15;
    private static final double URGENT = 0.35;
    /** The office's own category when neither folder lists object_category/1 (the thesis's first object). */
    private static final String MAIL = "Mail";

    private final Random rnd;
    private final DiffMessages.Knowledge known;

    /**
     * @param seed --seed
     * @param a what folder A knows
     * @param b what folder B knows
     */
    DiffCases(long seed, DiffMessages.Knowledge a, DiffMessages.Knowledge b) {
        this.rnd = new Random(seed);
        this.known = new DiffMessages.Knowledge(union(a, b, DiffMessages.Knowledge::people),
                union(a, b, DiffMessages.Knowledge::services), union(a, b, DiffMessages.Knowledge::places),
                union(a, b, DiffMessages.Knowledge::categories));
    }

    /**
     * @return what a case of requests needs that neither folder knows ("users", "services", "places"), or null
     *     when cases can be made
     */
    String missingForRequests() {
        return known.people().isEmpty() ? "users (user/5)" : known.services().isEmpty()
                ? "services (task_procedure_base:service/1)" : known.places().isEmpty() ? "places (location/1)" : null;
    }

    /** @return what a case of objects needs that neither folder knows, or null when cases can be made */
    String missingForObjects() {
        return known.people().isEmpty() ? "persons (person/6)" : null;
    }

    /** @return the next set of hospital requests, ids 1, 2, ... in arrival order */
    DiffMessages.Case requests(int number) {
        List<String> users = few(known.people());
        List<String> places = few(known.places());
        // From and To are mostly two places: a set of one place would be all refusals.
        List<ServiceRequest> out = new ArrayList<>();
        int n = 1 + rnd.nextInt(MOST);
        for (int id = 1; id <= n; id++) {
            if (!out.isEmpty() && rnd.nextDouble() < REPEAT) {
                ServiceRequest r = pick(out);
                out.add(new ServiceRequest(id, r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to()));
                continue;
            }
            String by = pick(users);
            String forWhom = rnd.nextBoolean() ? by : pick(users);
            String from = pick(places);
            String to = places.size() > 1 && rnd.nextDouble() > SAME_PLACE ? pick(without(places, from)) : from;
            out.add(new ServiceRequest(id, pick(known.services()), by, forWhom, from, to));
        }
        return new DiffMessages.Case(number, List.copyOf(out), List.of());
    }

    /** @return the next set of office objects, ids 1, 2, ...; sometimes none (nothing to deliver) */
    DiffMessages.Case objects(int number) {
        List<String> receivers = few(known.people());
        List<String> categories = known.categories().isEmpty() ? List.of(MAIL) : known.categories();
        List<DeliveryObject> out = new ArrayList<>();
        int n = rnd.nextInt(MOST + 1);
        for (int id = 1; id <= n; id++) {
            if (!out.isEmpty() && rnd.nextDouble() < REPEAT) {
                DeliveryObject o = pick(out);
                out.add(new DeliveryObject(id, o.category(), o.receiver(), o.confidential(), o.urgent()));
                continue;
            }
            boolean confidential = rnd.nextDouble() < CONFIDENTIAL;
            out.add(new DeliveryObject(id, pick(categories), pick(receivers), confidential,
                    !confidential && rnd.nextDouble() < URGENT));
        }
        return new DiffMessages.Case(number, List.of(), List.copyOf(out));
    }

    /**
     * @return 2 to FEW of the items (all of them when there are fewer), in the order drawn: two at least, so
     *     that a set has someone to tie with
     */
    private List<String> few(List<String> items) {
        List<String> left = new ArrayList<>(items);
        List<String> out = new ArrayList<>();
        int n = Math.min(left.size(), 2 + rnd.nextInt(FEW - 1));
        for (int i = 0; i < n; i++) {
            out.add(left.remove(rnd.nextInt(left.size())));
        }
        return List.copyOf(out);
    }

    private static List<String> without(List<String> items, String item) {
        return items.stream().filter(i -> !i.equals(item)).toList();
    }

    private <T> T pick(List<T> items) {
        return items.get(rnd.nextInt(items.size()));
    }

    private static List<String> union(DiffMessages.Knowledge a, DiffMessages.Knowledge b,
            Function<DiffMessages.Knowledge, List<String>> part) {
        LinkedHashSet<String> all = new LinkedHashSet<>(part.apply(a));
        all.addAll(part.apply(b));
        return List.copyOf(all);
    }
}
