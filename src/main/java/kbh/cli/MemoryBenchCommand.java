package kbh.cli;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.concurrent.Callable;
import kbh.bench.CsvFile;
import kbh.bench.MemoryBenchmark;
import kbh.bench.Sampler;
import kbh.memory.MemoryManager;
import kbh.memory.Recall;
import kbh.planner.KBPlanner;
import kbh.planner.MemoryFacts;
import kbh.scenario.ScenarioRunner;
import kbh.scenario.ScenarioScript;
import kbh.util.KbhHome;
import kbh.world.WorldModel;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code kbh bench memory}: the Memory Manager's ETA error on the hospital scenario with walkers after 1, 5 and 20
 * earlier runs, beside the straight-line estimate's, and the cost of recall before planning at 10,000 experiences.
 */
@Command(name = "memory", mixinStandardHelpOptions = true,
        description = {"ETA error (mean absolute, simulated seconds) of the hospital scenario with walkers after N"
                + " earlier runs remembered, beside the straight-line estimate; and the median time of recall before"
                + " planning with many experiences stored.", "Writes memory.csv into --out."})
public final class MemoryBenchCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--after", split = ",", paramLabel = "N", defaultValue = "1,5,20",
            description = "Measure after this many earlier runs (default: ${DEFAULT-VALUE}).")
    List<Integer> after;

    @Option(names = "--test-runs", defaultValue = "5",
            description = "Runs (other walkers) whose ETAs are checked (default: ${DEFAULT-VALUE}).")
    int testRuns;

    @Option(names = "--experiences", defaultValue = "10000",
            description = "Experiences stored when recall is timed (default: ${DEFAULT-VALUE}).")
    int experiences;

    @Option(names = "--seed", defaultValue = "13", description = "Seed of the walkers (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--quick", description = "A reduced run for a smoke test: tiny sampling budget.")
    boolean quick;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = ".", description = "Folder for memory.csv (default: here).")
    Path out;

    @Override
    public Integer call() throws Exception {
        if (after.isEmpty() || after.stream().anyMatch(n -> n < 1) || testRuns < 1 || experiences < 1) {
            throw new IllegalArgumentException("--after, --test-runs and --experiences must be at least 1");
        }
        PrintWriter pw = spec.commandLine().getOut();
        Path world = KbhHome.worlds().resolve("hospital.world");
        WorldModel model = WorldModel.load(world);
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        Path work = Files.createTempDirectory("kbh-bench-memory");
        List<MemoryBenchmark.DrivenRun> tests = new ArrayList<>();
        for (int t = 1; t <= testRuns; t++) {
            try (MemoryManager empty = MemoryManager.empty()) {
                ScenarioRunner.run(script(work, seed * 1000 + t, world), kb, world, empty);
                tests.add(MemoryBenchmark.DrivenRun.of(empty.stm().experiences()));
            }
        }
        MemoryBenchmark.LegEstimate straight = MemoryBenchmark.straightLine(model);
        double straightError = MemoryBenchmark.mean(errors(tests, straight));
        List<List<String>> csv = new ArrayList<>();
        pw.printf(Locale.ROOT, "%-34s %12s %22s%n", "hospital scenario with walkers", "ETA error s", "straight-line error s");
        Path memoryFile = work.resolve("learned.sqlite");
        int max = after.stream().mapToInt(Integer::intValue).max().getAsInt();
        for (int run = 1; run <= max; run++) {
            try (MemoryManager memory = MemoryManager.open(memoryFile, MemoryManager.DEFAULT_RETENTION_DAYS,
                    java.time.LocalDate::now)) {
                ScenarioRunner.run(script(work, seed * 1000 + 100 + run, world), kb, world, memory);
                if (after.contains(run)) {
                    List<Recall.LegDuration> learned = memory.stm().legDurations();
                    double err = MemoryBenchmark.mean(errors(tests, MemoryBenchmark.learned(learned, straight)));
                    pw.printf(Locale.ROOT, "%-34s %12.1f %22.1f%n", "after " + run + " earlier run(s)", err,
                            straightError);
                    csv.add(List.of("eta_error_after_runs", String.valueOf(run), fmt(err), fmt(straightError),
                            String.valueOf(tests.size())));
                }
            }
        }
        recallCost(pw, csv, kb, model, work);
        Files.createDirectories(out);
        CsvFile.write(out.resolve("memory.csv"), List.of("measure", "n", "value", "straight_line_or_p95", "samples"), csv);
        pw.println("wrote " + out.resolve("memory.csv"));
        pw.flush();
        return ExitCodes.OK;
    }

    private void recallCost(PrintWriter pw, List<List<String>> csv, KBPlanner kb, WorldModel model, Path work) {
        Path file = work.resolve("recall.sqlite");
        MemoryBenchmark.fill(file, model, experiences, seed);
        Sampler sampler = quick ? Sampler.tiny() : Sampler.full();
        try (MemoryManager memory = MemoryManager.open(file, MemoryManager.DEFAULT_RETENTION_DAYS,
                java.time.LocalDate::now)) {
            Sampler.Timing sql = sampler.measure(() -> MemoryBenchmark.recallOnce(memory, "nursesRoom", "femaleWard"));
            Sampler.Timing withPush = sampler.measure(() -> {
                long t0 = System.nanoTime();
                // beforePlanning reads the three aggregates itself: recalled once, as the planner thread does, not
                // again beside it (the figure once counted them twice). A fresh teach, with a MemoryFacts that has
                // written nothing yet, replaces every predicate: the cost after a new experience that changed them.
                memory.teach(new MemoryFacts(kb));
                memory.beforePlanning();
                memory.stm().legDuration("nursesRoom", "femaleWard"); // and the one learned leg of an ETA
                return System.nanoTime() - t0;
            });
            pw.printf(Locale.ROOT, "recall before planning, %,d experiences stored: median %.2f ms, p95 %.2f ms (%d runs)"
                    + "%n", experiences, sql.medianMs(), sql.p95Ms(), sql.reps());
            pw.printf(Locale.ROOT, "  and memory_facts replaced in the Policy-Base (JPL): median %.2f ms, p95 %.2f ms"
                    + " (%d runs)%n", withPush.medianMs(), withPush.p95Ms(), withPush.reps());
            csv.add(List.of("recall_ms", String.valueOf(experiences), fmt(sql.medianMs()), fmt(sql.p95Ms()),
                    String.valueOf(sql.reps())));
            csv.add(List.of("recall_and_memory_facts_ms", String.valueOf(experiences), fmt(withPush.medianMs()),
                    fmt(withPush.p95Ms()), String.valueOf(withPush.reps())));
        }
    }

    private static List<Double> errors(List<MemoryBenchmark.DrivenRun> runs, MemoryBenchmark.LegEstimate e) {
        List<Double> out = new ArrayList<>();
        runs.forEach(r -> out.addAll(MemoryBenchmark.etaErrors(r, e)));
        return out;
    }

    private static String fmt(double x) {
        return String.format(Locale.ROOT, "%.3f", x);
    }

    /**
     * @return the hospital scenario with two people walking the main corridor, their speeds and start times drawn
     *     from the seed, so that each run meets them elsewhere
     */
    private static ScenarioScript script(Path work, long seed, Path world) throws java.io.IOException {
        Random rnd = new Random(seed);
        String base = Files.readString(KbhHome.worlds().resolve("scenarios/hospital.scenario"))
                .replace("world ../hospital.world", "world " + world.toAbsolutePath());
        StringBuilder b = new StringBuilder(base).append('\n');
        for (int i = 0; i < 2; i++) {
            double speed = 0.4 + 0.5 * rnd.nextDouble();
            int start = rnd.nextInt(120);
            String route = i == 0 ? "-9,0 18.5,0" : "18.5,0 -9,0";
            b.append(String.format(Locale.ROOT, "person walker%d speed %.2f loop 1 start %d route %s%n", i, speed,
                    start, route));
        }
        Path file = work.resolve("hospital-" + seed + ".scenario");
        Files.writeString(file, b.toString());
        return ScenarioScript.read(file);
    }
}
