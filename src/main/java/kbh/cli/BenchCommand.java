package kbh.cli;

import kbh.planner.PolicySet;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import kbh.bench.ApiBenchmark;
import kbh.bench.ApiReport;
import kbh.bench.BenchResult;
import kbh.bench.Figures;
import kbh.bench.HospitalBenchRow;
import kbh.bench.HospitalPlannerBenchmark;
import kbh.bench.HospitalReport;
import kbh.bench.PlannerBenchmark;

import kbh.bench.Sampler;
import kbh.util.KbhHome;
import kbh.util.Printable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code kbh bench}: measurements of KBH against the thesis's evaluation (section 5.4). */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Benchmarks (thesis section 5.4).",
        subcommands = {BenchCommand.Planner.class, SimBenchCommand.class, BenchCommand.Api.class, MemoryBenchCommand.class,
            FleetBenchCommand.class, CallsBenchCommand.class})
public final class BenchCommand {

    /** Runs the command alone, before it is registered in {@link Kbh}. */
    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(new CommandLine(new BenchCommand()).execute(args));
    }

    /** {@code kbh bench planner}: planning time against EDB and IDB size (Figs. 5.4-1, 5.4-2). */
    @Command(name = "planner", mixinStandardHelpOptions = true,
            description = {"Time the office delivery planner on generated knowledge bases: persons x objects "
                    + "(Fig. 5.4-1) and three policy sets at EDB 30/60/120/240 (Fig. 5.4-2), through JPL, "
                    + "the swipl command alone and plain Java.",
                "Measures the office Policy-Base (--kb) and, beside it, office-scalable (--compare-kb; that one "
                    + "in a child JVM, since one JVM holds one Policy-Base). Each point runs through JPL and then "
                    + "swipl alone (or the other way round), side by side; it prints the JPL/swipl ratio at the "
                    + "largest point.",
                "Writes planner.csv, fig-5.4-1.png, fig-5.4-2.png and growth.png into --out.",
                "With --policy hospital: time planning 10 to 10,000 pending requests of generated hospitals "
                    + "(sorted_service_request/1, service_plan/1) through JPL, the swipl command alone and plain "
                    + "Java; writes planner-hospital.csv and growth-hospital.png."})
    public static final class Planner implements Callable<Integer> {
        @Spec
        CommandSpec spec;
        @Option(names = "--out", paramLabel = "DIR", description = "Output folder (default: the current folder).")
        Path out = Path.of(".");
        @Option(names = "--policy", paramLabel = "WORD",
                description = "Which planner: office (default) or hospital.")
        String policy = OFFICE;
        @Option(names = "--seed", description = "Seed of the generated knowledge bases (default: ${DEFAULT-VALUE}).")
        long seed = 5_4L;
        @Option(names = "--quick", description = "A reduced grid that finishes in under a minute.")
        boolean quick;
        @Option(names = "--rooms", description = "Rooms per generated office (default: ${DEFAULT-VALUE}, as the thesis).")
        int rooms = 3;
        @Option(names = "--swipl", paramLabel = "CMD", description = "The swipl command (default: ${DEFAULT-VALUE}).")
        String swipl = "swipl";
        @Option(names = "--no-swipl", description = "Leave out the swipl-alone backend.")
        boolean noSwipl;
        @Option(names = "--kb", paramLabel = "DIR",
                description = "The Policy-Base folder to measure (default: the bundled office/, or hospital/ with "
                        + "--policy hospital).")
        Path kb;
        @Option(names = "--compare-kb", paramLabel = "DIR",
                description = "A second office Policy-Base folder measured beside it, through JPL and swipl "
                        + "(default: the bundled office-scalable/).")
        Path compareKb;
        @Option(names = "--no-compare", description = "Measure only --kb.")
        boolean noCompare;
        @Option(names = "--keep-kbs", paramLabel = "DIR",
                description = "Keep the generated knowledge bases (kb-PERSONS-OBJECTS.P; hospital-N.P with --policy "
                        + "hospital) in DIR, e.g. for bench_breakdown.pl or bench_hospital_breakdown.pl.")
        Path keepKbs;

        private static final String OFFICE = "office";
        private static final String HOSPITAL = "hospital";
        /** Options that only the office benchmark has. */
        private static final List<String> OFFICE_ONLY = List.of("--rooms", "--compare-kb", "--no-compare");

        private PlannerBenchmark.Grid grid;
        private HospitalPlannerBenchmark.Grid hospitalGrid;
        private Sampler sampler;

        /** For tests: measures this grid with this budget instead of the full or quick ones. */
        public void grid(PlannerBenchmark.Grid g, Sampler s) {
            this.grid = g;
            this.sampler = s;
        }

        /** For tests: measures this hospital grid with this budget instead of the full or quick ones. */
        public void hospitalGrid(HospitalPlannerBenchmark.Grid g, Sampler s) {
            this.hospitalGrid = g;
            this.sampler = s;
        }

        @Override
        public Integer call() throws Exception {
            PrintWriter stdout = spec.commandLine().getOut();
            PrintWriter stderr = spec.commandLine().getErr();
            if (!policy.equals(OFFICE) && !policy.equals(HOSPITAL)) {
                stderr.println("kbh: --policy must be office or hospital, not '" + Printable.of(policy) + "'");
                return ExitCodes.BAD_INPUT;
            }
            if (policy.equals(HOSPITAL)) {
                return hospital(stdout, stderr);
            }
            if (rooms < 1) {
                stderr.println("kbh: --rooms must be at least 1");
                return ExitCodes.BAD_INPUT;
            }
            Files.createDirectories(out);
            PlannerBenchmark.Grid g = grid != null ? grid : quick ? PlannerBenchmark.Grid.quick()
                    : PlannerBenchmark.Grid.full();
            g = new PlannerBenchmark.Grid(g.persons(), g.objects(), g.idbEdbs(), grid != null ? g.rooms() : rooms);
            Sampler s = sampler != null ? sampler : quick ? Sampler.quick() : Sampler.full();
            Path main = kb != null ? kb : KbhHome.policyBase("office");
            Path second = compareKb != null ? compareKb : KbhHome.policyBase("office-scalable");
            for (Path dir : noCompare ? List.of(main) : List.of(main, second)) {
                if (!Files.isDirectory(dir)) {
                    stderr.println("kbh: " + dir + ": no such Policy-Base folder");
                    return ExitCodes.BAD_INPUT;
                }
            }
            PlannerBenchmark bench = new PlannerBenchmark(g, seed, s, noSwipl ? null : swipl, stderr, main);
            boolean compare = !noCompare && !PlannerBenchmark.kbName(main).equals(PlannerBenchmark.kbName(second));
            if (compare) {
                bench.alsoMeasure(second);
            }
            if (keepKbs != null) {
                bench.keepKnowledgeBases(keepKbs);
            }
            long t0 = System.nanoTime();
            List<BenchResult> results = bench.run();
            PlannerBenchmark.writeCsv(out.resolve("planner.csv"), results);
            Figures.write(out, results, g.idbEdbs(), g.rooms());
            stdout.print(PlannerBenchmark.table(results));
            stdout.println();
            StringBuilder r = new StringBuilder("IDB rules reached (counted from the loaded clauses; thesis):");
            for (PolicySet p : PolicySet.values()) {
                r.append(String.format(Locale.ROOT, " %s %d (%d)", p.label(), bench.rules().get(p), p.thesisRules()));
            }
            stdout.println(r);
            stdout.printf(Locale.ROOT, "KB Planner call overhead (goal true through JPL and the Prolog thread): "
                    + "median %.4f ms%n", bench.jplOverheadMs());
            results.stream().filter(x -> x.backend().equals("jpl") && x.set().equals(PolicySet.ALL.label())
                    && x.persons() == 100 && x.objects() == 20).forEach(x -> stdout.printf(Locale.ROOT,
                    "100 persons / 20 objects, all three policies, through JPL, %s: median %.4f ms, p95 %.4f ms "
                            + "(%d reps; thesis: < 250 ms on a Pentium IV with XSB)%n", x.kb(), x.medianMs(),
                    x.p95Ms(), x.reps()));
            int maxPersons = g.persons().stream().mapToInt(Integer::intValue).max().orElse(0);
            int maxObjects = g.objects().stream().mapToInt(Integer::intValue).max().orElse(0);
            results.stream().filter(x -> !x.backend().equals("java") && x.set().equals(PolicySet.ALL.label())
                    && x.persons() == maxPersons && x.objects() == maxObjects).forEach(x -> stdout.printf(Locale.ROOT,
                    "largest point, %d persons / %d objects, all three policies, %s on %s: median %.3f ms, "
                            + "p95 %.3f ms (%d reps)%n", maxPersons, maxObjects, x.backend(), x.kb(), x.medianMs(),
                    x.p95Ms(), x.reps()));
            PlannerBenchmark.ratioLines(results, maxPersons, maxObjects).forEach(stdout::println);
            stdout.printf(Locale.ROOT, "wrote %s, fig-5.4-1.png, fig-5.4-2.png, growth.png in %s (%.1f s)%n",
                    "planner.csv", out.toAbsolutePath().normalize(), (System.nanoTime() - t0) / 1e9);
            stdout.flush();
            return ExitCodes.OK;
        }

        /** {@code --policy hospital}: the hospital planner against the number of pending requests. */
        private int hospital(PrintWriter stdout, PrintWriter stderr) throws Exception {
            for (String o : OFFICE_ONLY) {
                if (spec.commandLine().getParseResult().hasMatchedOption(o)) {
                    stderr.println("kbh: " + o + " is an option of the office benchmark, not of --policy hospital");
                    return ExitCodes.BAD_INPUT;
                }
            }
            Path dir = kb != null ? kb : KbhHome.policyBase(HOSPITAL);
            if (!Files.isDirectory(dir)) {
                stderr.println("kbh: " + dir + ": no such Policy-Base folder");
                return ExitCodes.BAD_INPUT;
            }
            Files.createDirectories(out);
            HospitalPlannerBenchmark.Grid g = hospitalGrid != null ? hospitalGrid
                    : quick ? HospitalPlannerBenchmark.Grid.quick() : HospitalPlannerBenchmark.Grid.full();
            Sampler s = sampler != null ? sampler : quick ? Sampler.quick() : Sampler.full();
            HospitalPlannerBenchmark bench = new HospitalPlannerBenchmark(g, seed, s, noSwipl ? null : swipl,
                    stderr, dir);
            if (keepKbs != null) {
                bench.keepKnowledgeBases(keepKbs);
            }
            long t0 = System.nanoTime();
            List<HospitalBenchRow> rows = bench.run();
            HospitalPlannerBenchmark.writeCsv(out.resolve("planner-hospital.csv"), rows);
            HospitalReport.writeChart(out.resolve("growth-hospital.png"), rows);
            stdout.print(HospitalPlannerBenchmark.table(rows));
            stdout.println();
            HospitalReport.summary(rows).forEach(stdout::println);
            stdout.printf(Locale.ROOT, "wrote planner-hospital.csv, growth-hospital.png in %s (%.1f s)%n",
                    out.toAbsolutePath().normalize(), (System.nanoTime() - t0) / 1e9);
            stdout.flush();
            return ExitCodes.OK;
        }
    }

    /** {@code kbh bench api}: requests per second through kbh serve's HTTP API, and POST-to-plan-event latency. */
    @Command(name = "api", mixinStandardHelpOptions = true,
            description = {"Start kbh serve (hospital, --speed 1) as a child process on a fresh data folder and"
                    + " measure the requests accepted per second with concurrent clients, and per-request latency"
                    + " as the plan grows; then, in a second fresh server with the service started, the time from"
                    + " POST /api/requests to the request's plan event on /api/events.",
                "Runs from the jar only (java -jar target/kbh.jar bench api). Writes api.csv into --out."})
    public static final class Api implements Callable<Integer> {
        @Spec
        CommandSpec spec;
        @Option(names = "--out", paramLabel = "DIR", defaultValue = ".",
                description = "Folder for api.csv (default: the current folder).")
        Path out;
        @Option(names = "--clients", paramLabel = "N", defaultValue = "8",
                description = "Concurrent clients of the throughput run, 1 to 64 (default: ${DEFAULT-VALUE}).")
        int clients;
        @Option(names = "--requests", paramLabel = "N", defaultValue = "100",
                description = "Requests each client posts after the warm-up, 1 to 10000 (default: ${DEFAULT-VALUE}).")
        int requests;
        @Option(names = "--warmup", paramLabel = "N", defaultValue = "50",
                description = "Requests posted before the measured part, 0 to 10000 (default: ${DEFAULT-VALUE}).")
        int warmup;
        @Option(names = "--latency-samples", paramLabel = "K", defaultValue = "30",
                description = "Single requests timed to their plan event, 1 to 1000 (default: ${DEFAULT-VALUE}).")
        int latencySamples;
        @Option(names = "--queue", paramLabel = "N", defaultValue = "1000",
                description = "How full the queue run fills the queue, 10 to 2000 (default: ${DEFAULT-VALUE}).")
        int queue;
        @Option(names = "--max-seconds", paramLabel = "S", defaultValue = "90",
                description = "The throughput run stops posting after this long, 1 to 3600 (default: ${DEFAULT-VALUE}).")
        int maxSeconds;

        @Override
        public Integer call() throws Exception {
            PrintWriter stdout = spec.commandLine().getOut();
            PrintWriter stderr = spec.commandLine().getErr();
            String bad = range("--clients", clients, 1, 64);
            bad = bad != null ? bad : range("--requests", requests, 1, 10_000);
            bad = bad != null ? bad : range("--warmup", warmup, 0, 10_000);
            bad = bad != null ? bad : range("--latency-samples", latencySamples, 1, 1000);
            bad = bad != null ? bad : range("--max-seconds", maxSeconds, 1, 3600);
            bad = bad != null ? bad : range("--queue", queue, 10, 2000);
            if (bad != null) {
                stderr.println("kbh: " + bad);
                stderr.flush();
                return ExitCodes.BAD_INPUT;
            }
            ApiBenchmark.Settings settings = new ApiBenchmark.Settings(clients, requests, warmup, latencySamples,
                    Math.min(5, latencySamples), maxSeconds, queue);
            ApiBenchmark.Result r;
            try {
                r = new ApiBenchmark(settings, stderr).run();
            } catch (ApiBenchmark.Failure e) {
                stderr.println("kbh: bench api: " + e.getMessage());
                stderr.flush();
                return ExceptionExitCodes.INSTANCE.getExitCode(e);
            }
            stdout.print(ApiReport.table(settings, r));
            Path csv = ApiReport.writeCsv(out, settings, r);
            stdout.println("wrote " + csv.toAbsolutePath().normalize());
            stdout.flush();
            ApiBenchmark.notes(r).forEach(n -> stdout.println("note: " + n));
            List<String> problems = r.problems();
            problems.forEach(p -> stderr.println("kbh: bench api: " + p));
            stderr.flush();
            return problems.isEmpty() ? ExitCodes.OK : ExitCodes.REJECTED;
        }

        private static String range(String option, int value, int min, int max) {
            return value >= min && value <= max ? null
                    : option + " must be from " + min + " to " + max + ", not " + value;
        }
    }
}
