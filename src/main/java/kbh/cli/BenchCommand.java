package kbh.cli;

import kbh.planner.PolicySet;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import kbh.bench.BenchResult;
import kbh.bench.Figures;
import kbh.bench.PlannerBenchmark;

import kbh.bench.Sampler;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code kbh bench}: measurements of KBH against the thesis's evaluation (section 5.4). */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Benchmarks (thesis section 5.4).",
        subcommands = {BenchCommand.Planner.class, SimBenchCommand.class})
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
                "Writes planner.csv, fig-5.4-1.png, fig-5.4-2.png and growth.png into --out."})
    public static final class Planner implements Callable<Integer> {
        @Spec
        CommandSpec spec;
        @Option(names = "--out", paramLabel = "DIR", description = "Output folder (default: the current folder).")
        Path out = Path.of(".");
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
        @Option(names = "--keep-kbs", paramLabel = "DIR",
                description = "Keep the generated knowledge bases (kb-PERSONS-OBJECTS.P) in DIR, e.g. for bench_breakdown.pl.")
        Path keepKbs;

        private PlannerBenchmark.Grid grid;
        private Sampler sampler;

        /** For tests: measures this grid with this budget instead of the full or quick ones. */
        public void grid(PlannerBenchmark.Grid g, Sampler s) {
            this.grid = g;
            this.sampler = s;
        }

        @Override
        public Integer call() throws Exception {
            PrintWriter stdout = spec.commandLine().getOut();
            PrintWriter stderr = spec.commandLine().getErr();
            if (rooms < 1) {
                stderr.println("kbh: --rooms must be at least 1");
                return ExitCodes.BAD_INPUT;
            }
            Files.createDirectories(out);
            PlannerBenchmark.Grid g = grid != null ? grid : quick ? PlannerBenchmark.Grid.quick()
                    : PlannerBenchmark.Grid.full();
            g = new PlannerBenchmark.Grid(g.persons(), g.objects(), g.idbEdbs(), grid != null ? g.rooms() : rooms);
            Sampler s = sampler != null ? sampler : quick ? Sampler.quick() : Sampler.full();
            PlannerBenchmark bench = new PlannerBenchmark(g, seed, s, noSwipl ? null : swipl, stderr);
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
                    && x.persons() == 100 && x.objects() == 20).findFirst().ifPresent(x -> stdout.printf(Locale.ROOT,
                    "100 persons / 20 objects, all three policies, through JPL: median %.4f ms, p95 %.4f ms "
                            + "(%d reps; thesis: < 250 ms on a Pentium IV with XSB)%n", x.medianMs(), x.p95Ms(),
                    x.reps()));
            stdout.printf(Locale.ROOT, "wrote %s, fig-5.4-1.png, fig-5.4-2.png, growth.png in %s (%.1f s)%n",
                    "planner.csv", out.toAbsolutePath().normalize(), (System.nanoTime() - t0) / 1e9);
            stdout.flush();
            return ExitCodes.OK;
        }
    }
}
