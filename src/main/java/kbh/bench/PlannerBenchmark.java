package kbh.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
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

    /**
     * Runs every point through JPL and the swipl driver one right after the other (so that both backends of a
     * point see the same minute of a shared machine; which one goes first alternates from point to point), then
     * through the Java floor, then the second folder's two backends in the same way in a child JVM.
     */
    public List<BenchResult> run() {
        List<Point> pts = points();
        List<BenchResult> out = new ArrayList<>(runJplAndSwipl(pts));
        out.addAll(runJava(pts));
        if (secondDir != null) {
            out.addAll(new SecondPolicyBase(secondDir, grid, seed, sampler, log, swipl).run());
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

    /**
     * Runs the jpl backend and, with a swipl command, the swipl driver beside it on this benchmark's folder (the
     * child JVM of {@link SecondPolicyBase}).
     */
    public List<BenchResult> runJplBesideSwipl() {
        return runJplAndSwipl(points());
    }

    private static Point point(BenchResult r) {
        for (PolicySet s : PolicySet.values()) {
            if (s.label().equals(r.set())) {
                return new Point(s, r.persons(), r.objects());
            }
        }
        throw new IllegalStateException("unknown set " + r.set());
    }

    /** Runs the points through JPL and, when there is a swipl command, through the driver beside each. */
    private List<BenchResult> runJplAndSwipl(List<Point> pts) {
        if (swipl == null) {
            return runJpl(pts, null);
        }
        Path tmp = kbFolder();
        try (SwiplDriver driver = new SwiplDriver(swipl, policyDir, tmp, sampler)) {
            return runJpl(pts, driver);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot run " + swipl + " (give --swipl PATH or --no-swipl)", e);
        } finally {
            if (keepKbs == null) {
                CsvFile.deleteTree(tmp);
            }
        }
    }

    /** @param driver the swipl driver to measure each point with right after (or before) JPL, or null */
    private List<BenchResult> runJpl(List<Point> pts, SwiplDriver driver) {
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
        for (int i = 0; i < pts.size(); i++) {
            Point p = pts.get(i);
            OfficeKb data = kb(p);
            boolean swiplFirst = driver != null && i % 2 == 1;
            if (swiplFirst) {
                out.add(swipl(driver, p, data));
            }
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
            if (driver != null && !swiplFirst) {
                out.add(swipl(driver, p, data));
            }
        }
        return out;
    }

    private BenchResult swipl(SwiplDriver driver, Point p, OfficeKb data) {
        try {
            BenchResult r = result(p, "swipl", kbName(policyDir), driver.measure(p, data));
            progress(r);
            return r;
        } catch (IOException e) {
            throw new UncheckedIOException("the swipl benchmark driver stopped", e);
        }
    }

    /** @return the folder for the swipl driver's facts files: --keep-kbs's, or a fresh temporary one */
    private Path kbFolder() {
        try {
            return keepKbs != null ? Files.createDirectories(keepKbs) : Files.createTempDirectory("kbh-bench-");
        } catch (IOException e) {
            throw new UncheckedIOException("cannot make a folder for the generated knowledge bases", e);
        }
    }

    /**
     * Keeps the generated knowledge bases (kb-PERSONS-OBJECTS.P, the facts the swipl driver reads) in a
     * folder, so that src/main/prolog/bench/bench_breakdown.pl can be run on the same ones afterwards.
     */
    public void keepKnowledgeBases(Path dir) {
        this.keepKbs = dir;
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

    /** Writes planner.csv. */
    public static void writeCsv(Path file, List<BenchResult> results) {
        CsvFile.writeResults(file, BenchResult.HEADER, results.stream().map(BenchResult::cells).toList());
    }

    /**
     * @return for each Policy-Base folder measured through both JPL and swipl: the JPL/swipl ratio of the medians
     *     at the largest point (set all), then the highest ratio over the grid's points (set all) and where it is
     */
    public static List<String> ratioLines(List<BenchResult> results, int maxPersons, int maxObjects) {
        Map<String, List<BenchResult>> jplByKb = new LinkedHashMap<>();
        for (BenchResult r : results) {
            if (r.backend().equals("jpl") && r.set().equals(PolicySet.ALL.label()) && swiplOf(r, results) != null) {
                jplByKb.computeIfAbsent(r.kb(), k -> new ArrayList<>()).add(r);
            }
        }
        List<String> lines = new ArrayList<>();
        jplByKb.forEach((kb, jpl) -> {
            for (BenchResult j : jpl) {
                if (j.persons() == maxPersons && j.objects() == maxObjects) {
                    BenchResult s = swiplOf(j, results);
                    lines.add(String.format(Locale.ROOT, "largest point, %d persons / %d objects, %s: JPL/swipl %.2f"
                            + " (medians: JPL %.3f ms, swipl alone %.3f ms)", maxPersons, maxObjects, kb,
                            j.medianMs() / s.medianMs(), j.medianMs(), s.medianMs()));
                }
            }
            BenchResult w = jpl.stream().max(Comparator.comparingDouble(j -> j.medianMs()
                    / swiplOf(j, results).medianMs())).orElseThrow();
            lines.add(String.format(Locale.ROOT, "highest JPL/swipl over the grid, %s: %.2f at %d persons / %d objects",
                    kb, w.medianMs() / swiplOf(w, results).medianMs(), w.persons(), w.objects()));
        });
        return lines;
    }

    /** @return the swipl row of the same folder, set and point as a jpl row, or null */
    private static BenchResult swiplOf(BenchResult jpl, List<BenchResult> results) {
        return results.stream().filter(x -> x.backend().equals("swipl") && x.kb().equals(jpl.kb())
                && x.set().equals(jpl.set()) && x.persons() == jpl.persons() && x.objects() == jpl.objects())
                .findFirst().orElse(null);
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
