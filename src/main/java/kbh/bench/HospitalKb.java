package kbh.bench;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServiceRequest;

/**
 * A generated hospital knowledge base for the hospital planner benchmark (issue 16, item 3): the static
 * EDB of users and the dynamic EDB of pending service requests, every request one the bundled hospital
 * Policy-Base accepts (From and To are two different places).
 *
 * <p>Users come in every category of user_priority_policy.P -- doctors, nurses, emergency, VIP and
 * regular patients -- and the first five are one of each, so even the smallest point has all five ranks.
 * Requests ({@code 1..n}, the id being the arrival order the policy knows) are made by users drawn
 * uniformly, so that many users make several requests and many share a rank: the ties the policy's
 * "first come, first served" has to break. The policy has no arrival time besides the id, so two
 * requests never arrive "at the same time".
 *
 * @param users user/5 facts
 * @param requests service_request/6 facts, ids ascending from 1
 */
public record HospitalKb(List<HospitalUser> users, List<ServiceRequest> requests) {
    /**
     * The places of location_name2id.P with their ids, aliases included: requests go between these, and the
     * Java floor maps them to ids as location_id/2 does.
     */
    public static final Map<String, Long> LOCATION_IDS = locationIds();

    /** Category, designation and share of the users; the rank each gets from user_priority_policy.P. */
    private record Kind(String category, String designation, String office, double share, int rank) {
    }

    private static final List<Kind> KINDS = List.of(
            new Kind("doctor", "Medical Officer", "doctorsRoom", 0.10, 101),
            new Kind("nurse", "Senior Nurse", "nursesRoom", 0.20, 201),
            new Kind("patient", "Emergency Patient", "intensiveCareUnit", 0.10, 301),
            new Kind("patient", "VIP Patient", "vipCabin", 0.10, 311),
            new Kind("patient", "Regular Patient", "maleWard", 0.50, 321));

    /** What a patient may ask for (service_execution_policy.P: information and guidance only). */
    private static final List<String> PATIENT_SERVICES = List.of("provideInfo", "guidePatient");
    /** What a doctor or a nurse may ask for; all of them may be done for a patient. */
    private static final List<String> STAFF_SERVICES =
            List.of("guidePatient", "deliverMedicine", "provideInfo", "deliverObject");

    /** @return how many users a point with n requests has: one for every two requests, at least five */
    public static int usersFor(int requests) {
        return Math.max(KINDS.size(), requests / 2);
    }

    /**
     * Generates a knowledge base; the same arguments always give the same facts.
     *
     * @param requests number of pending requests, at least 1
     * @param seed the benchmark's seed
     */
    public static HospitalKb generate(int requests, long seed) {
        if (requests < 1) {
            throw new IllegalArgumentException("need at least one request, not " + requests);
        }
        Random rnd = new Random(seed * 1_000_003L + requests * 7919L);
        int n = usersFor(requests);
        List<HospitalUser> users = new ArrayList<>();
        List<HospitalUser> patients = new ArrayList<>();
        for (int i = 1; i <= n; i++) {
            Kind k = i <= KINDS.size() ? KINDS.get(i - 1) : kind(rnd.nextDouble());
            HospitalUser u = new HospitalUser(String.format("%c%05d", k.category().charAt(0), i),
                    k.designation() + " " + i, k.category(), k.designation(), k.office());
            users.add(u);
            if (u.category().equals("patient")) {
                patients.add(u);
            }
        }
        List<String> places = List.copyOf(LOCATION_IDS.keySet());
        List<ServiceRequest> reqs = new ArrayList<>();
        for (int id = 1; id <= requests; id++) {
            HospitalUser by = users.get(rnd.nextInt(n));
            boolean patient = by.category().equals("patient");
            List<String> services = patient ? PATIENT_SERVICES : STAFF_SERVICES;
            String service = services.get(rnd.nextInt(services.size()));
            // A patient asks for itself half the time; every service of the hospital may be for a patient.
            HospitalUser forUser = patient && rnd.nextBoolean() ? by : patients.get(rnd.nextInt(patients.size()));
            String from = places.get(rnd.nextInt(places.size()));
            reqs.add(new ServiceRequest(id, service, by.id(), forUser.id(), from, elsewhere(from, places, rnd)));
        }
        return new HospitalKb(List.copyOf(users), List.copyOf(reqs));
    }

    /**
     * @return the rank user_priority_policy.P gives a user (smaller is served first)
     * @throws IllegalArgumentException for a user the policy gives no rank
     */
    public static int rank(HospitalUser u) {
        for (Kind k : KINDS) {
            if (k.category().equals(u.category())
                    && (!k.category().equals("patient") || k.designation().equals(u.designation()))) {
                return k.rank();
            }
        }
        throw new IllegalArgumentException("no rank for user " + u.id() + " (" + u.category() + ", "
                + u.designation() + ")");
    }

    /**
     * @return a place with another location id than from: the Policy-Base refuses a request to the same place
     *     (same_place), and hospitalEntrance is another name of westCorridorLeft
     */
    private static String elsewhere(String from, List<String> places, Random rnd) {
        Long id = LOCATION_IDS.get(from);
        List<String> others = places.stream().filter(p -> !LOCATION_IDS.get(p).equals(id)).toList();
        return others.get(rnd.nextInt(others.size()));
    }

    private static Kind kind(double u) {
        double acc = 0;
        for (Kind k : KINDS) {
            acc += k.share();
            if (u < acc) {
                return k;
            }
        }
        return KINDS.get(KINDS.size() - 1);
    }

    /** @return the facts in Prolog syntax, one per line (read by the swipl driver) */
    public String toPrologFacts() {
        StringBuilder sb = new StringBuilder(80 * (users.size() + requests.size()));
        for (HospitalUser u : users) {
            sb.append("user(").append(OfficeKb.q(u.id())).append(',').append(OfficeKb.q(u.name())).append(',')
                    .append(OfficeKb.q(u.category())).append(',').append(OfficeKb.q(u.designation())).append(',')
                    .append(OfficeKb.q(u.office())).append(").\n");
        }
        for (ServiceRequest r : requests) {
            sb.append("service_request(").append(r.id()).append(',').append(OfficeKb.q(r.service())).append(',')
                    .append(OfficeKb.q(r.requestedBy())).append(',').append(OfficeKb.q(r.requestedFor()))
                    .append(',').append(OfficeKb.q(r.from())).append(',').append(OfficeKb.q(r.to())).append(").\n");
        }
        return sb.toString();
    }

    private static Map<String, Long> locationIds() {
        Map<String, Long> m = new LinkedHashMap<>();
        String[] rooms = {"nursesRoom", "doctorsRoom", "supportRoom", "drugStore", "receptionRoom",
            "intensiveCareUnit", "dinningRoom", "diagnosticLab", "femaleWard", "maleWard", "vipCabin"};
        for (int i = 0; i < rooms.length; i++) {
            m.put(rooms[i], 101L + i);
        }
        String[] corridor = {"westCorridorLeft", "westCorridorMiddle", "westCorridorRight", "centerCorridorLeft",
            "centerCorridorMiddle", "centerCorridorRight", "eastCorridorLeft", "eastCorridorMiddle",
            "eastCorridorRight"};
        for (int i = 0; i < corridor.length; i++) {
            m.put(corridor[i], 1001L + i);
        }
        m.put("hospitalEntrance", 1001L);
        m.put("hospitalExit", 1003L);
        return java.util.Collections.unmodifiableMap(m);
    }
}
