package kbh.bench;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import java.util.function.Function;
import kbh.fleet.Assigner;
import kbh.fleet.CostOnlyAssigner;
import kbh.fleet.PolicyAssigner;
import kbh.fleet.RoundRobinAssigner;
import kbh.planner.FleetPolicy;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.HospitalUser;
import kbh.util.EventKind;
import kbh.util.KbhHome;
import kbh.util.Timeline;

/**
 * The fleet benchmark (issue 25): a generated hospital shift to be served by fleets of 1, 2 and 4 robots under
 * three assignment rules (the Policy-Base's fleet policy, a cost-only rule in the manner of Open-RMF's bidding,
 * and round robin), and the row each run gives: throughput, each user category's wait from request to service
 * start, and how long the fleet's decisions took. {@code kbh bench fleet} runs each as a fleet scenario.
 */
public final class FleetBenchmark {
    /**
     * Where the robots of a fleet of up to four are docked, each in front of the Nurses Room (the start point) and
     * out of everyone's way: two inside the room beside its door, two in the exit lobby, west of the visitor's walk.
     */
    private static final List<String> DOCKS = List.of("-11.4 2.2 0 -90", "-8.7 2.2 0 -90", "-10.4 -2.2 0 90",
            "-10.4 -3.2 0 90");
    /** The hospital's rooms, where a generated request begins and ends. */
    private static final List<String> ROOMS = List.of("receptionRoom", "nursesRoom", "doctorsRoom",
            "intensiveCareUnit", "diagnosticLab", "vipCabin", "drugStore", "femaleWard", "maleWard", "dinningRoom",
            "supportRoom");
    /** How the requester's rank (user_priority_policy:user_rank/2) is named in the table. */
    private static final Map<Integer, String> CATEGORY = Map.of(101, "doctor", 201, "nurse", 301, "emergency",
            311, "vip", 321, "patient");

    /**
     * One row: a rule on a fleet size.
     *
     * @param rule the assignment rule's name
     * @param robots the fleet's size
     * @param requests requests in the shift
     * @param completed requests completed
     * @param refused requests the door refused (the access policy's quota of requests a user may have waiting)
     * @param perHour completed requests per simulated hour, until the last completion
     * @param waitSeconds per category: {p50, p95} of the wait from request to service start, simulated seconds
     * @param decisionMedianMs the fleet's decisions, median wall-clock milliseconds
     * @param decisionP95Ms the same, 95th percentile
     * @param wallSeconds the run's wall-clock time
     */
    public record Row(String rule, int robots, int requests, int completed, int refused, double perHour,
            Map<String, double[]> waitSeconds, double decisionMedianMs, double decisionP95Ms, double wallSeconds) {
    }

    /**
     * The shift.
     *
     * @param requests how many requests
     * @param hours over how many simulated hours they arrive
     * @param seed the generator's seed
     */
    public record Shift(int requests, double hours, long seed) {
    }

    private FleetBenchmark() {
    }

    /** @return the three rules, by the names the table shows, made on the Policy-Base's fleet policy */
    public static Map<String, Function<FleetPolicy, Assigner>> rules() {
        Map<String, Function<FleetPolicy, Assigner>> rules = new LinkedHashMap<>();
        rules.put("fleet policy", PolicyAssigner::new);
        rules.put("cost only", CostOnlyAssigner::new);
        rules.put("round robin", RoundRobinAssigner::new);
        return rules;
    }

    /**
     * One row from a fleet run.
     *
     * @param events the run's timeline
     * @param report the run's final report (a refused request is one line)
     * @param decisionNanos each decision's wall-clock time
     * @param askedBy who asked each request, by id
     * @param ranks each user's rank, by id ({@link #ranks})
     */
    public static Row row(String rule, int robots, int requests, List<Timeline.Event> events, List<String> report,
            List<Long> decisionNanos, Map<Long, String> askedBy, Map<String, Integer> ranks, double wall) {
        Map<Long, Long> asked = new HashMap<>();
        Map<Long, Long> started = new HashMap<>();
        long lastDone = 0;
        int completed = 0;
        for (Timeline.Event e : events) {
            if (e.kind() == EventKind.ASSIGNED) {
                asked.putIfAbsent(e.requestId(), e.simMillis());
            } else if (e.kind() == EventKind.SERVICE_STARTED) {
                started.putIfAbsent(e.requestId(), e.simMillis());
            } else if (e.kind() == EventKind.SERVICE_COMPLETED) {
                completed++;
                lastDone = Math.max(lastDone, e.simMillis());
            }
        }
        // Refused at the fleet (the quota) or at a robot's door (a duplicate): each is a line of the report.
        int refused = (int) report.stream().filter(l -> l.contains("): refused (")).count();
        Map<String, List<Double>> waits = new LinkedHashMap<>();
        for (String c : List.of("doctor", "emergency", "nurse", "vip", "patient")) {
            waits.put(c, new ArrayList<>());
        }
        for (Map.Entry<Long, Long> s : started.entrySet()) {
            Long a = asked.get(s.getKey());
            String who = askedBy.get(s.getKey());
            Integer rank = who == null ? null : ranks.get(who);
            if (a != null && rank != null) {
                waits.get(CATEGORY.get(rank)).add((s.getValue() - a) / 1000.0);
            }
        }
        Map<String, double[]> summary = new LinkedHashMap<>();
        waits.forEach((c, w) -> summary.put(c, new double[] {percentile(w, 50), percentile(w, 95)}));
        List<Double> ms = decisionNanos.stream().map(n -> n / 1e6).toList();
        double hours = lastDone / 3_600_000.0;
        return new Row(rule, robots, requests, completed, refused, hours > 0 ? completed / hours : 0, summary,
                percentile(ms, 50), percentile(ms, 95), wall);
    }

    /** @return each user's rank (user_priority_policy:user_rank/2), by id */
    public static Map<String, Integer> ranks(KBPlanner kb) {
        HospitalPlanner hospital = new HospitalPlanner(kb);
        Map<String, Integer> out = new HashMap<>();
        for (HospitalUser u : hospital.users()) {
            out.put(u.id(), hospital.rank(u.id()));
        }
        return out;
    }

    /** @return the shift as a scenario file: the robots start, then the requests at random times, seeded */
    public static String shiftScenario(KBPlanner kb, Shift shift) {
        Random rnd = new Random(shift.seed());
        HospitalPlanner hospital = new HospitalPlanner(kb);
        List<String[]> users = new ArrayList<>();
        List<String> patients = new ArrayList<>();
        Map<String, List<String>> may = new HashMap<>();
        for (HospitalUser u : hospital.users()) {
            users.add(new String[] {u.id(), u.category()});
            if (u.category().equals("patient")) {
                patients.add(u.id());
            }
            may.put(u.id(), hospital.mayRequest(u.id()));
        }
        List<Long> times = new ArrayList<>();
        for (int i = 0; i < shift.requests(); i++) {
            times.add(2000 + (long) (rnd.nextDouble() * shift.hours() * 3_600_000));
        }
        times.sort(null);
        StringBuilder b = new StringBuilder("# A generated hospital shift for kbh bench fleet: ").append(shift.requests())
                .append(" requests over ").append(shift.hours()).append(" h, seed ").append(shift.seed()).append('\n')
                .append("scenario hospital\n")
                .append("time-limit ").append(Timeline.clock((long) (shift.hours() * 4 * 3_600_000) + 3_600_000))
                .append('\n').append("at 00:00:01 start\n");
        for (long t : times) {
            String[] u = users.get(rnd.nextInt(users.size()));
            List<String> services = may.get(u[0]);
            String service = services.get(rnd.nextInt(services.size()));
            String forWhom = u[1].equals("patient") && !service.equals("deliverMedicine") ? u[0]
                    : patients.get(rnd.nextInt(patients.size()));
            String from = ROOMS.get(rnd.nextInt(ROOMS.size()));
            String to = from;
            while (to.equals(from)) {
                to = ROOMS.get(rnd.nextInt(ROOMS.size()));
            }
            b.append(String.format(Locale.ROOT, "at %s request %s %s %s %s %s%n", Timeline.clock(t), u[0], service,
                    forWhom, from, to));
        }
        return b.toString();
    }

    /** @return the hospital's floor with n robots, r1 to rn, at the first n docks */
    public static String fleetWorld(int n) {
        if (n < 1 || n > DOCKS.size()) {
            throw new IllegalArgumentException("a fleet of 1 to " + DOCKS.size() + " robots, not " + n);
        }
        StringBuilder b = new StringBuilder("# kbh bench fleet: the hospital's floor with " + n + " robot(s)\n");
        b.append("include \"").append(KbhHome.worlds().resolve("kbh.inc")).append("\"\n");
        b.append("include \"").append(KbhHome.worlds().resolve("hospital-floor.inc")).append("\"\n");
        for (int i = 0; i < n; i++) {
            b.append("pioneer2dx( name \"r").append(i + 1).append("\" pose [ ").append(DOCKS.get(i)).append(" ] )\n");
        }
        return b.toString();
    }

    /** @return the p-th percentile (nearest rank) of the values, NaN for none */
    static double percentile(List<Double> values, double p) {
        if (values.isEmpty()) {
            return Double.NaN;
        }
        List<Double> sorted = new ArrayList<>(values);
        sorted.sort(null);
        int k = (int) Math.ceil(p / 100.0 * sorted.size()) - 1;
        return sorted.get(Math.max(0, Math.min(sorted.size() - 1, k)));
    }
}
