package kbh.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServiceRequest;

/**
 * The hospital's planning policies written directly in Java: the floor the hospital Policy-Base is compared
 * with in the planner benchmark. sorted_service_request/1 lists the valid requests by the requester's rank
 * (user_priority_policy.P), and among users of one rank -- as among the requests of one user -- by ascending
 * request id (first come, first served); service_plan/1 gives From and To of each request in that order, as
 * location ids. Requests are taken to be valid (the benchmark generates only valid ones and checks that the
 * Policy-Base refuses none), so this is one stable sort by rank of requests already in id order.
 */
public final class HospitalFloorPlanner {
    private final long[] ids;
    private final int[] ranks;
    private final String[] from;
    private final String[] to;

    /** Indexes users by id once, as SWI-Prolog's first-argument index on user/5 does. */
    public HospitalFloorPlanner(HospitalKb kb) {
        Map<String, Integer> rankById = new HashMap<>();
        for (HospitalUser u : kb.users()) {
            rankById.put(u.id(), HospitalKb.rank(u));
        }
        List<ServiceRequest> rs = new ArrayList<>(kb.requests());
        rs.sort((a, b) -> Long.compare(a.id(), b.id()));
        int n = rs.size();
        ids = new long[n];
        ranks = new int[n];
        from = new String[n];
        to = new String[n];
        for (int i = 0; i < n; i++) {
            ServiceRequest r = rs.get(i);
            Integer rank = rankById.get(r.requestedBy());
            if (rank == null) {
                throw new IllegalArgumentException("request " + r.id() + " is by " + r.requestedBy()
                        + ", who is not a user");
            }
            ids[i] = r.id();
            ranks[i] = rank;
            from[i] = r.from();
            to[i] = r.to();
        }
    }

    /** @return the request positions in plan order: by rank, then by id (the input is in id order) */
    private Integer[] order() {
        Integer[] pos = new Integer[ids.length];
        for (int i = 0; i < pos.length; i++) {
            pos[i] = i;
        }
        Arrays.sort(pos, (a, b) -> Integer.compare(ranks[a], ranks[b])); // a stable merge sort
        return pos;
    }

    /** @return the request ids in service order, as sorted_service_request/1 */
    public List<Long> sortedRequests() {
        List<Long> out = new ArrayList<>(ids.length);
        for (int i : order()) {
            out.add(ids[i]);
        }
        return out;
    }

    /** @return From and To of every request in service order, as location ids: service_plan/1 */
    public List<Long> servicePlan() {
        return locations(order());
    }

    private List<Long> locations(Integer[] order) {
        List<Long> out = new ArrayList<>(2 * order.length);
        // looked up at plan time, as service_plan/1 calls location_id/2 for each
        for (int i : order) {
            out.add(locationId(from[i]));
            out.add(locationId(to[i]));
        }
        return out;
    }

    /**
     * Plans once, for timing: the order and its locations.
     *
     * @return a number derived from the answer, so the work cannot be optimised away
     */
    public long run() {
        Integer[] order = order();
        List<Long> locs = locations(order);
        return ids[order[0]] + locs.get(locs.size() - 1);
    }

    private static long locationId(String name) {
        Long id = HospitalKb.LOCATION_IDS.get(name);
        if (id == null) {
            throw new IllegalArgumentException("no location id for " + name);
        }
        return id;
    }
}
