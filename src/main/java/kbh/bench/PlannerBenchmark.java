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
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import kbh.util.KbhHome;
import kbh.planner.KBPlanner;
import kbh.planner.PlannerProbe;
import kbh.planner.PolicySet;
import kbh.planner.office.OfficePlanner;

/**
 * The planner benchmark of the thesis's section 5.4: time to produce an
 * office delivery plan as the EDB grows (Fig. 5.4-1) and as the IDB grows
 * (Fig. 5.4-2), through three backends -- the KB Planner from Java (JPL),
 * the swipl command alone, and the policies written in plain Java.
 */
public final class PlannerBenchmark {
    /** Backends in the order they run and are reported. */
    public static final List<String> BACKENDS = List.of("jpl", "swipl", "java");

    /**
     * What to measure.
     *
     * @param persons person counts of the Fig. 5.4-1 grid
     * @param objects object counts of the grid (a line each)
     * @param idbEdbs Fig. 5.4-2's EDBs as {objects, persons}; each is measured with all three policy sets
     * @param rooms rooms of every generated office
     */
    public record Grid(List<Integer> persons, List<Integer> objects, List<int[]> idbEdbs, int rooms) {
        /** The thesis's grid: persons 17..10000, objects 7..1000, EDB 30/60/120/240, 3 rooms. */
        public static Grid full() {
            return new Grid(List.of(17, 50, 100, 200, 1000, 10000), List.of(7, 10, 17, 20, 37, 100, 1000),
                    List.of(new int[] {10, 17}, new int[] {7, 50}, new int[] {17, 100}, new int[] {37, 200}), 3);
        }

        /** A reduced grid for --quick: under a minute on 2 cores. */
        public static Grid quick() {
            return new Grid(List.of(17, 100, 1000), List.of(7, 20, 100),
                    List.of(new int[] {10, 17}, new int[] {17, 100}), 3);
        }
    }

    /** One point of the sweep. */
    public record Point(PolicySet set, int persons, int objects) {
    }

    private final Grid grid;
    private final long seed;
    private final Sampler sampler;
    private final String swipl;
    private final PrintWriter log;
    private final Path policyDir;
    private Path secondDir;
    private final Map<PolicySet, Integer> rules = new LinkedHashMap<>();
    private double jplOverheadMs = Double.NaN;
    private Path keepKbs;

    /**
     * @param grid the points
     * @param seed seed of the generated knowledge bases
     * @param sampler repetition rule
     * @param swipl the swipl command, or null to skip that backend
     * @param log progress lines (stderr)
     * @param policyDir the office Policy-Base folder the jpl and swipl backends run
     */
    public PlannerBenchmark(Grid grid, long seed, Sampler sampler, String swipl, PrintWriter log, Path policyDir) {
        this.grid = grid;
        this.seed = seed;
        this.sampler = sampler;
        this.swipl = swipl;
        this.log = log;
        this.policyDir = policyDir;
    }

    /**
     * Measures a second office Policy-Base folder too (office-scalable beside office), through JPL in a
     * child JVM -- one JVM holds one Policy-Base, and the two folders have the same module names -- and
     * through the swipl driver.
     */
    public void alsoMeasure(Path dir) {
        this.secondDir = dir;
    }

    /** @return the name a Policy-Base folder has in planner.csv's kb column: its own name */
    public static String kbName(Path dir) {
        return dir.toAbsolutePath().normalize().getFileName().toString();
    }

    /** @return the points: the grid with the full plan, then the two smaller IDB sets at Fig. 5.4-2's EDBs */
    public List<Point> points() {
        List<Point> pts = new ArrayList<>();
        for (int o : grid.objects()) {
            for (int p : grid.persons()) {
                pts.add(new Point(PolicySet.ALL, p, o));
            }
        }
        for (int[] e : grid.idbEdbs()) {
            for (PolicySet s : PolicySet.values()) {
                Point pt = new Point(s, e[1], e[0]);
                if (!pts.contains(pt)) {
                    pts.add(pt);
                }
            }
        }
        return pts;
    }

    /** @return the knowledge base of a point (the same for every set and backend) */
    public OfficeKb kb(Point p) {
        return OfficeKb.generate(p.persons(), p.objects(), grid.rooms(), seed);
    }

    /** @return rules reached by each set's goal, counted on the loaded Policy-Base (after {@link #run}) */
    public Map<PolicySet, Integer> rules() {
        return rules;
    }

    /** @return median ms of a KB Planner call of the goal {@code true}: the JPL and thread hand-off cost */
    public double jplOverheadMs() {
        return jplOverheadMs;
    }

    /** Runs every point through every backend, one backend after the other, then the second folder's. */
    public List<BenchResult> run() {
        List<Point> pts = points();
        List<BenchResult> out = new ArrayList<>(runJpl(pts));
        if (swipl != null) {
            Map<String, Integer> counts = new HashMap<>();
            rules.forEach((set, n) -> counts.put(set.label(), n));
            out.addAll(runSwipl(pts, policyDir, counts));
        }
        out.addAll(runJava(pts));
        if (secondDir != null) {
            List<BenchResult> second = new SecondPolicyBase(secondDir, grid, seed, sampler, log).runJpl();
            out.addAll(second);
            if (swipl != null) {
                Map<String, Integer> counts = new HashMap<>();
                second.forEach(r -> counts.put(r.set(), r.rules()));
                out.addAll(runSwipl(pts, secondDir, counts));
            }
        }
        Map<Point, Integer> order = new HashMap<>();
        for (int i = 0; i < pts.size(); i++) {
            order.put(pts.get(i), i);
        }
        List<String> kbs = List.of(kbName(policyDir), BenchResult.NO_KB);
        out.sort(Comparator.comparingInt((BenchResult r) -> order.get(point(r)))
                .thenComparingInt(r -> kbs.contains(r.kb()) ? 0 : 1)
                .thenComparingInt(r -> BACKENDS.indexOf(r.backend())));
        return out;
    }

    /** Runs only the jpl backend on this benchmark's folder (the child JVM of {@link SecondPolicyBase}). */
    public List<BenchResult> runJplOnly() {
        return runJpl(points());
    }

    private static Point point(BenchResult r) {
        for (PolicySet s : PolicySet.values()) {
            if (s.label().equals(r.set())) {
                return new Point(s, r.persons(), r.objects());
            }
        }
        throw new IllegalStateException("unknown set " + r.set());
    }

    private List<BenchResult> runJpl(List<Point> pts) {
        Path dir = policyDir;
        KBPlanner kb = new KBPlanner(dir, Duration.ofMinutes(30));
        OfficePlanner office = new OfficePlanner(kb);
        PlannerProbe probe = new PlannerProbe(kb);
        for (PolicySet s : PolicySet.values()) {
            rules.put(s, probe.ruleCount(dir, s));
        }
        jplOverheadMs = sampler.measure(() -> {
            long t0 = System.nanoTime();
            probe.askTrue();
            return System.nanoTime() - t0;
        }).medianMs();
        List<BenchResult> out = new ArrayList<>();
        for (Point p : pts) {
            OfficeKb data = kb(p);
            office.setPersons(data.persons());
            office.setRooms(data.rooms());
            office.setObjects(data.objects());
            if (!probe.requestValid()) {
                throw new IllegalStateException("generated request is not valid at " + p);
            }
            probe.collectGarbage();
            Sampler.Timing t = sampler.measure(() -> {
                long t0 = System.nanoTime();
                boolean solved = probe.run(p.set());
                long dt = System.nanoTime() - t0;
                if (!solved) {
                    throw new IllegalStateException("goal failed at " + p + ": " + p.set().goal());
                }
                return dt;
            });
            out.add(result(p, "jpl", kbName(dir), t));
            progress(out.get(out.size() - 1));
        }
        return out;
    }

    /**
     * Keeps the generated knowledge bases (kb-PERSONS-OBJECTS.P, the facts the swipl driver reads) in a
     * folder, so that src/main/prolog/bench/bench_breakdown.pl can be run on the same ones afterwards.
     */
    public void keepKnowledgeBases(Path dir) {
        this.keepKbs = dir;
    }

    /** @param ruleCounts rules each set's goal reaches in dir, by set label (counted by the jpl run) */
    private List<BenchResult> runSwipl(List<Point> pts, Path dir, Map<String, Integer> ruleCounts) {
        Path tmp = null;
        try {
            tmp = keepKbs != null ? Files.createDirectories(keepKbs) : Files.createTempDirectory("kbh-bench-");
            StringBuilder points = new StringBuilder();
            Map<String, Path> factsFiles = new HashMap<>();
            for (Point p : pts) {
                String key = p.persons() + "-" + p.objects();
                Path f = factsFiles.get(key);
                if (f == null) {
                    f = tmp.resolve("kb-" + key + ".P");
                    Files.writeString(f, kb(p).toPrologFacts(), StandardCharsets.UTF_8);
                    factsFiles.put(key, f);
                }
                points.append("point(").append(p.set().label()).append(',').append(p.persons()).append(',')
                        .append(p.objects()).append(',').append(OfficeKb.q(f.toString())).append(",(")
                        .append(p.set().goal()).append(")).\n");
            }
            Path pointsFile = tmp.resolve("points.P");
            Files.writeString(pointsFile, points.toString(), StandardCharsets.UTF_8);
            List<String> cmd = new ArrayList<>(List.of(swipl,
                    KbhHome.get().resolve("src/main/prolog/bench/bench_planner.pl").toString(),
                    dir.toString(), pointsFile.toString()));
            cmd.addAll(sampler.driverArgs());
            Path errFile = tmp.resolve("stderr.txt");
            Process proc = new ProcessBuilder(cmd).redirectError(errFile.toFile()).start();
            List<BenchResult> out = new ArrayList<>();
            Map<String, Point> byKey = new HashMap<>();
            for (Point p : pts) {
                byKey.put(p.set().label() + "," + p.persons() + "," + p.objects(), p);
            }
            try (BufferedReader r = new BufferedReader(
                    new InputStreamReader(proc.getInputStream(), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    String[] f = line.split(",");
                    if (f.length != 7 || !f[3].equals("swipl")) {
                        log.println("swipl: " + line);
                        continue;
                    }
                    Point p = byKey.get(f[0] + "," + f[1] + "," + f[2]);
                    out.add(result(p, "swipl", kbName(dir), ruleCounts.getOrDefault(p.set().label(), -1), new Sampler.Timing(Integer.parseInt(f[4]),
                            Double.parseDouble(f[5]), Double.parseDouble(f[6]))));
                    progress(out.get(out.size() - 1));
                }
            }
            int code = proc.waitFor();
            if (code != 0 || out.size() != pts.size()) {
                throw new IllegalStateException("the swipl benchmark driver failed (exit " + code + "): "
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
                deleteTree(tmp);
            }
        }
    }

    private List<BenchResult> runJava(List<Point> pts) {
        List<BenchResult> out = new ArrayList<>();
        long[] sink = {0};
        for (Point p : pts) {
            JavaFloorPlanner floor = new JavaFloorPlanner(kb(p));
            Sampler.Timing t = sampler.measure(() -> {
                long t0 = System.nanoTime();
                sink[0] += floor.run(p.set());
                return System.nanoTime() - t0;
            });
            out.add(result(p, "java", BenchResult.NO_KB, t));
            progress(out.get(out.size() - 1));
        }
        if (sink[0] == 42) {
            log.println(); // keeps the sink alive
        }
        return out;
    }

    private BenchResult result(Point p, String backend, String kb, Sampler.Timing t) {
        return result(p, backend, kb, rules.getOrDefault(p.set(), -1), t);
    }

    private static BenchResult result(Point p, String backend, String kb, int ruleCount, Sampler.Timing t) {
        return new BenchResult(p.set().label(), p.persons(), p.objects(), ruleCount, backend, kb, t.reps(),
                t.medianMs(), t.p95Ms());
    }



    private void progress(BenchResult r) {
        log.printf(Locale.ROOT, "  %-6s %-15s %-13s persons %5d objects %4d: median %.4f ms (%d reps)%n",
                r.backend(), r.kb(), r.set(), r.persons(), r.objects(), r.medianMs(), r.reps());
        log.flush();
    }

    private static void deleteTree(Path dir) {
        if (dir == null) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // a temp folder left behind is harmless
        }
    }

    /** Writes planner.csv. */
    public static void writeCsv(Path file, List<BenchResult> results) {
        try {
            CsvFile.write(file, BenchResult.HEADER, results.stream().map(BenchResult::cells).toList());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file, e);
        }
    }

    /** @return the results as a fixed-width table, one row per point, the backends side by side */
    public static String table(List<BenchResult> results) {
        Map<String, Map<String, BenchResult>> rows = new LinkedHashMap<>();
        for (BenchResult r : results) {
            rows.computeIfAbsent(r.set() + "," + r.persons() + "," + r.objects(), k -> new TreeMap<>())
                    .put(r.backend(), r);
        }
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "%-13s %7s %7s %5s", "set", "persons", "objects", "rules"));
        for (String b : BACKENDS) {
            sb.append(String.format(Locale.ROOT, " | %-5s %11s %11s %6s", b, "median us", "p95 us", "reps"));
        }
        sb.append('\n');
        for (Map<String, BenchResult> row : rows.values()) {
            BenchResult any = row.values().iterator().next();
            sb.append(String.format(Locale.ROOT, "%-13s %7d %7d %5d", any.set(), any.persons(), any.objects(),
                    any.rules()));
            for (String b : BACKENDS) {
                BenchResult r = row.get(b);
                if (r == null) {
                    sb.append(String.format(Locale.ROOT, " | %-5s %11s %11s %6s", b, "-", "-", "-"));
                } else {
                    sb.append(String.format(Locale.ROOT, " | %-5s %11.2f %11.2f %6d", b, r.medianMs() * 1000, r.p95Ms() * 1000,
                            r.reps()));
                }
            }
            sb.append('\n');
        }
        return sb.toString();
    }
}
