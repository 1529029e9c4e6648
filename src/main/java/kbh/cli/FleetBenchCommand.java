package kbh.cli;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import kbh.bench.CsvFile;
import kbh.bench.FleetBenchmark;
import java.util.Map;
import java.util.function.Function;
import kbh.fleet.Assigner;
import kbh.memory.MemoryManager;
import kbh.planner.FleetPolicy;
import kbh.planner.KBPlanner;
import kbh.scenario.FleetScenarioRunner;
import kbh.scenario.ScenarioScript;
import kbh.util.KbhHome;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code kbh bench fleet}: a generated hospital shift on fleets of 1, 2 and 4 robots under three assignment rules. */
@Command(name = "fleet", mixinStandardHelpOptions = true,
        description = {"A generated hospital shift (requests at seeded random times, the bundled users and rooms) served"
                + " by fleets of 1, 2 and 4 robots on the hospital's floor, each under the Policy-Base's fleet policy, a"
                + " cost-only rule (the robot that finishes first, whoever asks) and round robin. Prints throughput,"
                + " each user category's wait from request to service start (p50/p95, simulated seconds) and the"
                + " fleet's decision time (wall-clock).", "Writes fleet.csv into --out."})
public final class FleetBenchCommand implements Callable<Integer> {
    private static final List<String> CATEGORIES = List.of("doctor", "emergency", "nurse", "vip", "patient");

    @Spec
    CommandSpec spec;

    @Option(names = "--quick", description = "30 requests over 20 simulated minutes (under two minutes).")
    boolean quick;

    @Option(names = "--requests", defaultValue = "200", description = "Requests in the shift (default ${DEFAULT-VALUE}).")
    int requests;

    @Option(names = "--hours", defaultValue = "2", description = "Simulated hours they arrive over (default ${DEFAULT-VALUE}).")
    double hours;

    @Option(names = "--seed", defaultValue = "1", description = "Seed of the generated shift (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--robots", split = ",", paramLabel = "N", defaultValue = "1,2,4",
            description = "Fleet sizes, 1 to 4 each (default ${DEFAULT-VALUE}).")
    List<Integer> robots;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = ".", description = "Folder for fleet.csv (default: here).")
    Path out;

    @Option(names = "--keep", paramLabel = "DIR", description = "Keep the shift's scenario and the fleets' worlds in"
            + " DIR, to run one row again: kbh scenario --scenario DIR/shift.scenario --world DIR/hospital-2-robots.world")
    Path keep;

    @Override
    public Integer call() throws Exception {
        PrintWriter pw = spec.commandLine().getOut();
        int n = quick ? 30 : requests;
        double h = quick ? 20 / 60.0 : hours;
        if (n < 1 || n > 2000 || !(h > 0 && h <= 24) || robots.stream().anyMatch(r -> r < 1 || r > 4)) {
            spec.commandLine().getErr().println("kbh: bench fleet takes --requests 1 to 2000, --hours in (0, 24] and"
                    + " --robots from 1 to 4 each");
            return ExitCodes.BAD_INPUT;
        }
        FleetBenchmark.Shift shift = new FleetBenchmark.Shift(n, h, seed);
        pw.printf(Locale.ROOT, "kbh bench fleet: %d requests over %.2f simulated h (seed %d), robots %s%n", n, h, seed,
                robots);
        pw.printf("%-12s %6s %9s %7s %8s  %-60s %15s %7s%n", "rule", "robots", "done", "refused", "per h",
                "wait p50/p95 s: doctor | emergency | nurse | vip | patient", "decide ms p50/95", "wall s");
        pw.flush();
        Path dir = keep != null ? Files.createDirectories(keep) : Files.createTempDirectory("kbh-bench-fleet");
        List<List<String>> csv = new ArrayList<>();
        try {
            run(shift, robots, dir, row -> {
                StringBuilder waits = new StringBuilder();
                List<String> line = new ArrayList<>(List.of(row.rule(), String.valueOf(row.robots()),
                        String.valueOf(row.requests()), String.valueOf(row.completed()), String.valueOf(row.refused()),
                        f1(row.perHour())));
                for (String c : CATEGORIES) {
                    double[] w = row.waitSeconds().get(c);
                    waits.append(waits.length() == 0 ? "" : " | ").append(f0(w[0])).append('/').append(f0(w[1]));
                    line.add(f1(w[0]));
                    line.add(f1(w[1]));
                }
                line.addAll(List.of(f1(row.decisionMedianMs()), f1(row.decisionP95Ms()), f1(row.wallSeconds())));
                csv.add(line);
                pw.printf(Locale.ROOT, "%-12s %6d %4d/%-4d %7d %8.1f  %-60s %7.1f/%-7.1f %7.1f%n", row.rule(),
                        row.robots(), row.completed(), row.requests(), row.refused(), row.perHour(), waits, row.decisionMedianMs(),
                        row.decisionP95Ms(), row.wallSeconds());
                pw.flush();
            });
        } finally {
            deleteUnlessKept(dir);
        }
        List<String> header = new ArrayList<>(List.of("rule", "robots", "requests", "completed", "refused",
                "completed_per_hour"));
        for (String c : CATEGORIES) {
            header.add(c + "_wait_p50_s");
            header.add(c + "_wait_p95_s");
        }
        header.addAll(List.of("decision_p50_ms", "decision_p95_ms", "wall_s"));
        Files.createDirectories(out);
        CsvFile.write(out.resolve("fleet.csv"), header, csv);
        pw.println("wrote " + out.resolve("fleet.csv"));
        return ExitCodes.OK;
    }

    /** Runs the shift on every fleet size under every rule, each a fleet scenario; {@code each} hears each row. */
    static List<FleetBenchmark.Row> run(FleetBenchmark.Shift shift, List<Integer> sizes, Path dir,
            java.util.function.Consumer<FleetBenchmark.Row> each) throws java.io.IOException, InterruptedException {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        Map<String, Integer> ranks = FleetBenchmark.ranks(kb);
        Path scenario = dir.resolve("shift.scenario");
        Files.writeString(scenario, FleetBenchmark.shiftScenario(kb, shift));
        List<FleetBenchmark.Row> rows = new ArrayList<>();
        for (int n : sizes) {
            Path world = dir.resolve("hospital-" + n + "-robots.world");
            Files.writeString(world, FleetBenchmark.fleetWorld(n));
            for (Map.Entry<String, Function<FleetPolicy, Assigner>> rule : FleetBenchmark.rules().entrySet()) {
                ScenarioScript script = ScenarioScript.read(scenario);
                long t0 = System.nanoTime();
                FleetScenarioRunner.Run run;
                try (MemoryManager memory = MemoryManager.empty()) {
                    run = FleetScenarioRunner.run(script, kb, world, memory, rule.getValue());
                }
                double wall = (System.nanoTime() - t0) / 1e9;
                FleetBenchmark.Row row = FleetBenchmark.row(rule.getKey(), n, shift.requests(), run.result().events(),
                        run.result().report(), run.decisionNanos(), run.askedBy(), ranks, wall);
                rows.add(row);
                each.accept(row);
            }
        }
        return rows;
    }

    private void deleteUnlessKept(Path dir) throws java.io.IOException {
        if (keep != null) {
            return;
        }
        try (java.util.stream.Stream<Path> files = Files.walk(dir)) {
            for (Path f : files.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
        }
    }

    private static String f0(double x) {
        return Double.isNaN(x) ? "-" : String.format(Locale.ROOT, "%.0f", x);
    }

    private static String f1(double x) {
        return Double.isNaN(x) ? "" : String.format(Locale.ROOT, "%.1f", x);
    }
}
