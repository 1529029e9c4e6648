package kbh.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.LongSupplier;
import java.util.stream.Collectors;
import kbh.planner.HospitalProbe;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.util.KbhHome;

/**
 * The hospital planner benchmark (issue 16, item 3): time to plan n pending requests of a generated hospital
 * ({@link HospitalKb}) through three backends -- the KB Planner from Java (JPL), the swipl command alone
 * (src/main/prolog/bench/bench_hospital.pl) and the ordering written in plain Java
 * ({@link HospitalFloorPlanner}). At every point the Policy-Base's answer must be the floor's, and the
 * Policy-Base must refuse none of the generated requests; otherwise the run stops with an error.
 */
public final class HospitalPlannerBenchmark {
    /** Backends in the order they run and are reported. */
    public static final List<String> BACKENDS = PlannerBenchmark.BACKENDS;
    /** The two goals the hospital planner asks to plan: the order of the requests, then their locations. */
    public static final String PLAN = "plan";
    /**
     * {@link #PLAN} after asking, for every request, why the Policy-Base would refuse it: HospitalPlanner.plan().
     * The swipl driver's set_goal/2 says the same in Prolog.
     */
    public static final String PLAN_CHECKED = "plan_checked";
    /** The sets, in the order they are reported; the Java floor runs {@link #PLAN} only. */
    public static final List<String> SETS = List.of(PLAN, PLAN_CHECKED);

    /** @param requests the pending-request counts, ascending */
    public record Grid(List<Integer> requests) {
        /** 10 to 10,000 pending requests, about three points a decade. */
        public static Grid full() {
            return new Grid(List.of(10, 30, 100, 300, 1000, 3000, 10000));
        }

        /** A reduced grid for --quick: well under 30 s. */
        public static Grid quick() {
            return new Grid(List.of(10, 100, 1000));
        }
    }

    private final Grid grid;
    private final long seed;
    private final Sampler sampler;
    private final String swipl;
    private final PrintWriter log;
    private final Path policyDir;
    private Path keepKbs;

    /**
     * @param grid the points
     * @param seed seed of the generated hospitals
     * @param sampler repetition rule
     * @param swipl the swipl command, or null to skip that backend
     * @param log progress lines (stderr)
     * @param policyDir the hospital Policy-Base folder the jpl and swipl backends run
     */
    public HospitalPlannerBenchmark(Grid grid, long seed, Sampler sampler, String swipl, PrintWriter log,
            Path policyDir) {
        this.grid = grid;
        this.seed = seed;
        this.sampler = sampler;
        this.swipl = swipl;
        this.log = log;
        this.policyDir = policyDir;
    }

    /** Keeps the generated facts files (hospital-N.P, as the swipl driver reads them) in a folder. */
    public void keepKnowledgeBases(Path dir) {
        this.keepKbs = dir;
    }

    /** @return the hospital of a point (the same for every set and backend) */
    public HospitalKb kb(int requests) {
        return HospitalKb.generate(requests, seed);
    }

    /** Runs every point through every backend, one backend after the other; rows by point, set, backend. */
    public List<HospitalBenchRow> run() {
        List<HospitalBenchRow> out = new ArrayList<>(runJpl());
        if (swipl != null) {
            out.addAll(runSwipl());
        }
        out.addAll(runJava());
        out.sort(Comparator.comparingInt(HospitalBenchRow::requests)
                .thenComparingInt(r -> SETS.indexOf(r.set()))
                .thenComparingInt(r -> BACKENDS.indexOf(r.backend())));
        return out;
    }

    private List<HospitalBenchRow> runJpl() {
        HospitalPlanner hospital = new HospitalPlanner(new KBPlanner(policyDir, Duration.ofMinutes(30)));
        HospitalProbe probe = new HospitalProbe(hospital.kb());
        String kbName = PlannerBenchmark.kbName(policyDir);
        List<HospitalBenchRow> out = new ArrayList<>();
        for (int n : grid.requests()) {
            HospitalKb data = kb(n);
            hospital.setUsers(data.users());
            hospital.setRequests(data.requests());
            checkPoint(n, probe, new HospitalFloorPlanner(data));
            probe.collectGarbage();
            out.add(row(PLAN, data, "jpl", kbName, sampler.measure(timed(() -> {
                if (probe.sortedRequests() == null || probe.servicePlan() == null) {
                    throw new IllegalStateException("the hospital Policy-Base found no plan at " + n + " requests");
                }
            }))));
            probe.collectGarbage();
            out.add(row(PLAN_CHECKED, data, "jpl", kbName, sampler.measure(timed(() -> {
                if (!hospital.plan().valid()) {
                    throw new IllegalStateException("the hospital Policy-Base refused a request at " + n + " requests");
                }
            }))));
        }
        return out;
    }

    /**
     * The benchmark times right answers only: the Policy-Base refuses none of the generated requests, and its
     * order and locations are the Java floor's.
     */
    private static void checkPoint(int n, HospitalProbe probe, HospitalFloorPlanner floor) {
        int refused = probe.refusals();
        if (refused != 0) {
            throw new IllegalStateException("the hospital Policy-Base refuses " + refused + " of the " + n
                    + " generated requests");
        }
        requireSame("sorted_service_request/1", n, floor.sortedRequests(), probe.sortedRequests());
        requireSame("service_plan/1", n, floor.servicePlan(), probe.servicePlan());
    }

    /**
     * @param what the goal whose answer is compared
     * @throws IllegalStateException naming the first position where the Java floor and the Policy-Base differ
     */
    static void requireSame(String what, int n, List<Long> floor, List<Long> prolog) {
        if (floor.equals(prolog)) {
            return;
        }
        if (prolog == null) {
            throw new IllegalStateException(what + " failed at " + n + " requests; the Java floor has an answer");
        }
        int i = 0;
        while (i < floor.size() && i < prolog.size() && floor.get(i).equals(prolog.get(i))) {
            i++;
        }
        throw new IllegalStateException(what + " at " + n + " requests: the Java floor and the Policy-Base differ"
                + " at position " + (i + 1) + " (floor " + (i < floor.size() ? floor.get(i) : "ends") + ", Prolog "
                + (i < prolog.size() ? prolog.get(i) : "ends") + ")");
    }

    private List<HospitalBenchRow> runSwipl() {
        Path tmp = null;
        try {
            tmp = keepKbs != null ? Files.createDirectories(keepKbs) : Files.createTempDirectory("kbh-hbench-");
            StringBuilder points = new StringBuilder();
            Map<String, HospitalKb> byKey = new HashMap<>();
            for (int n : grid.requests()) {
                HospitalKb data = kb(n);
                HospitalFloorPlanner floor = new HospitalFloorPlanner(data);
                Path f = tmp.resolve("hospital-" + n + ".P");
                Files.writeString(f, data.toPrologFacts() + "expected(" + floor.sortedRequests() + ", "
                        + floor.servicePlan() + ").\n", StandardCharsets.UTF_8);
                for (String set : SETS) {
                    points.append("point(").append(set).append(',').append(n).append(',')
                            .append(data.users().size()).append(',').append(OfficeKb.q(f.toString()))
                            .append(").\n"); // the driver knows each set's goal
                    byKey.put(set + "," + n, data);
                }
            }
            Path pointsFile = tmp.resolve("points.P");
            Files.writeString(pointsFile, points.toString(), StandardCharsets.UTF_8);
            List<String> cmd = new ArrayList<>(List.of(swipl,
                    KbhHome.get().resolve("src/main/prolog/bench/bench_hospital.pl").toString(),
                    policyDir.toString(), pointsFile.toString()));
            cmd.addAll(sampler.driverArgs());
            Path errFile = tmp.resolve("stderr.txt");
            Process proc = new ProcessBuilder(cmd).redirectError(errFile.toFile()).start();
            String kbName = PlannerBenchmark.kbName(policyDir);
            List<HospitalBenchRow> out = new ArrayList<>();
            try (BufferedReader r = new BufferedReader(
                    new InputStreamReader(proc.getInputStream(), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    String[] f = line.split(",");
                    HospitalKb data = f.length == 7 && f[3].equals("swipl") ? byKey.get(f[0] + "," + f[1]) : null;
                    if (data == null) {
                        log.println("swipl: " + line);
                        continue;
                    }
                    out.add(row(f[0], data, "swipl", kbName, new Sampler.Timing(Integer.parseInt(f[4]),
                            Double.parseDouble(f[5]), Double.parseDouble(f[6]))));
                }
            }
            int code = proc.waitFor();
            if (code != 0 || out.size() != byKey.size()) {
                throw new IllegalStateException("the swipl hospital benchmark driver failed (exit " + code + "): "
                        + String.join(" | ", Files.readAllLines(errFile)));
            }
            return out;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot run " + swipl + " (give --swipl PATH or --no-swipl)", e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } finally {
            if (keepKbs == null) {
                CsvFile.deleteTree(tmp);
            }
        }
    }

    private List<HospitalBenchRow> runJava() {
        List<HospitalBenchRow> out = new ArrayList<>();
        long[] sink = {0};
        for (int n : grid.requests()) {
            HospitalKb data = kb(n);
            HospitalFloorPlanner floor = new HospitalFloorPlanner(data);
            out.add(row(PLAN, data, "java", BenchResult.NO_KB, sampler.measure(() -> {
                long t0 = System.nanoTime();
                sink[0] += floor.run();
                return System.nanoTime() - t0;
            })));
        }
        if (sink[0] == 42) {
            log.println(); // keeps the sink alive
        }
        return out;
    }

    private static LongSupplier timed(Runnable once) {
        return () -> {
            long t0 = System.nanoTime();
            once.run();
            return System.nanoTime() - t0;
        };
    }

    private HospitalBenchRow row(String set, HospitalKb data, String backend, String kb, Sampler.Timing t) {
        HospitalBenchRow r = new HospitalBenchRow(set, data.requests().size(), data.users().size(), backend, kb,
                t.reps(), t.medianMs(), t.p95Ms());
        log.printf(Locale.ROOT, "  %-6s %-10s %-12s requests %5d users %5d: median %.4f ms (%d reps)%n",
                r.backend(), r.kb(), r.set(), r.requests(), r.users(), r.medianMs(), r.reps());
        log.flush();
        return r;
    }

    /** Writes planner-hospital.csv. */
    public static void writeCsv(Path file, List<HospitalBenchRow> rows) {
        CsvFile.writeResults(file, HospitalBenchRow.HEADER, rows.stream().map(HospitalBenchRow::cells).toList());
    }

    /** @return the rows as a fixed-width table, one line per point and set, the backends side by side */
    public static String table(List<HospitalBenchRow> rows) {
        Map<String, Map<String, HospitalBenchRow>> lines = rows.stream().collect(Collectors.groupingBy(
                r -> r.set() + "," + r.requests(), java.util.LinkedHashMap::new,
                Collectors.toMap(HospitalBenchRow::backend, r -> r)));
        StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "%-12s %8s %6s", "set", "requests", "users"));
        for (String b : BACKENDS) {
            sb.append(String.format(Locale.ROOT, " | %-5s %11s %11s %6s", b, "median us", "p95 us", "reps"));
        }
        sb.append('\n');
        for (Map<String, HospitalBenchRow> line : lines.values()) {
            HospitalBenchRow any = line.values().iterator().next();
            sb.append(String.format(Locale.ROOT, "%-12s %8d %6d", any.set(), any.requests(), any.users()));
            for (String b : BACKENDS) {
                HospitalBenchRow r = line.get(b);
                sb.append(r == null ? String.format(Locale.ROOT, " | %-5s %11s %11s %6s", b, "-", "-", "-")
                        : String.format(Locale.ROOT, " | %-5s %11.2f %11.2f %6d", b, r.medianMs() * 1000,
                                r.p95Ms() * 1000, r.reps()));
            }
            sb.append('\n');
        }
        return sb.toString();
    }
}
