package kbh.cli;

import kbh.util.KbhHome;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import kbh.planner.KBPlanner;
import kbh.scenario.ScenarioRunner;
import kbh.scenario.ScenarioResult;
import kbh.scenario.ScenarioScript;
import kbh.bench.CsvFile;
import kbh.bench.SimBenchmark;
import kbh.sim.SimMethod;
import kbh.world.WorldModel;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code kbh bench sim}: how much faster than real time the simulated world and a whole scenario run. */
@Command(name = "sim", mixinStandardHelpOptions = true,
        description = {"Real-time factor of the simulation on both bundled worlds, with and without the laser, "
                + "while the Controller drives a tour of every place; and the wall time of a whole hospital scenario.",
            "Each tour is timed by the floor's method and, interleaved in the same run, by the method before "
                + "issue 28 (every walker a JBox2D body, every beam a World.raycast): the same tour, another cost.",
            "Writes sim.csv into --out."})
public final class SimBenchCommand implements Callable<Integer> {
    private static final List<String> HEADER = List.of("what", "laser", "sim_seconds", "runs", "median_wall_seconds",
            "median_real_time_factor", "before_median_wall_seconds", "speed_up");
    private static final String ROW = "%-32s %-6s %12.0f %12.3f %14.0f %14s %9s%n";

    @Spec
    CommandSpec spec;

    @Option(names = "--seconds", defaultValue = "600", description = "Simulated seconds per run (default ${DEFAULT-VALUE}).")
    double seconds;

    @Option(names = "--runs", defaultValue = "3", description = "Timed runs per point, after one warm-up (default ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = ".", description = "Folder for sim.csv (default: here).")
    Path out;

    @Option(names = "--walkers", split = ",", paramLabel = "N", defaultValue = "1,10,50,200",
            description = "Crowds walking the hospital's corridors, laser on (default ${DEFAULT-VALUE}).")
    List<Integer> walkers;

    @Override
    public Integer call() throws IOException, InterruptedException {
        PrintWriter pw = spec.commandLine().getOut();
        if (!(seconds > 0 && seconds <= 86_400) || runs < 1 || runs > 100
                || walkers.stream().anyMatch(n -> n < 0 || n > 1000)) {
            spec.commandLine().getErr().println("kbh: bench sim takes --seconds in (0, 86400], --runs 1 to 100 and"
                    + " --walkers from 0 to 1000 each");
            return ExitCodes.BAD_INPUT;
        }
        List<List<String>> csv = new ArrayList<>();
        pw.printf("%-32s %-6s %12s %12s %14s %14s %9s%n", "world / run", "laser", "simulated s", "median wall s",
                "x real time", "before: wall s", "speed-up");
        for (String name : List.of("hospital.world", "office.world")) {
            WorldModel world = WorldModel.load(KbhHome.worlds().resolve(name));
            for (boolean laser : new boolean[] {true, false}) {
                tour(pw, csv, name + " tour", world, laser);
            }
        }
        WorldModel hospital = WorldModel.load(KbhHome.worlds().resolve("hospital.world"));
        for (int n : walkers) {
            tour(pw, csv, "hospital.world tour, " + n + " walker" + (n == 1 ? "" : "s"),
                    SimBenchmark.crowded(hospital, n), true);
        }
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        ScenarioScript script = ScenarioScript.read(KbhHome.worlds().resolve("scenarios/hospital.scenario"));
        Path world = KbhHome.worlds().resolve("hospital.world");
        ScenarioRunner.run(script, kb, world); // warm-up
        double[] wall = new double[runs];
        double sim = 0;
        for (int i = 0; i < runs; i++) {
            long t0 = System.nanoTime();
            ScenarioResult r = ScenarioRunner.run(script, kb, world);
            wall[i] = (System.nanoTime() - t0) / 1e9;
            sim = r.finalPose().time();
        }
        double med = median(wall);
        pw.printf(Locale.ROOT, ROW, "hospital scenario (whole run)", "on", sim, med, sim / med, "", "");
        csv.add(row("hospital scenario", true, sim, med, Double.NaN));
        Files.createDirectories(out);
        CsvFile.write(out.resolve("sim.csv"), HEADER, csv);
        pw.println("wrote " + out.resolve("sim.csv"));
        pw.flush();
        return ExitCodes.OK;
    }

    /**
     * Times a tour of the world by the floor's method and by the method before issue 28, runs interleaved so that
     * both meet the same load: one warm-up run of each (the JIT compiles the hot paths), then the median of --runs
     * pairs.
     */
    private void tour(PrintWriter pw, List<List<String>> csv, String what, WorldModel world, boolean laser) {
        SimBenchmark.run(world, Math.min(60, seconds), laser, SimMethod.FEW_BODIES);
        SimBenchmark.run(world, Math.min(60, seconds), laser, SimMethod.ALL_BODIES);
        double[] wall = new double[runs];
        double[] before = new double[runs];
        double sim = 0;
        for (int i = 0; i < runs; i++) {
            // Each method goes first in every other pair, so that neither always meets the JIT or the load first.
            List<SimMethod> order = i % 2 == 0 ? List.of(SimMethod.FEW_BODIES, SimMethod.ALL_BODIES)
                    : List.of(SimMethod.ALL_BODIES, SimMethod.FEW_BODIES);
            for (SimMethod m : order) {
                SimBenchmark.Result r = SimBenchmark.run(world, seconds, laser, m);
                (m == SimMethod.FEW_BODIES ? wall : before)[i] = r.wallSeconds();
                sim = r.simSeconds();
            }
        }
        double med = median(wall);
        double medBefore = median(before);
        pw.printf(Locale.ROOT, ROW, what, laser ? "on" : "off", sim, med, sim / med,
                String.format(Locale.ROOT, "%.3f", medBefore), String.format(Locale.ROOT, "%.2fx", medBefore / med));
        csv.add(row(what, laser, sim, med, medBefore));
    }

    /**
     * @return a row of sim.csv: seconds without decimals, the wall times with four, the factor with one, the
     *     speed-up over the method before issue 28 with two (both empty where it was not timed)
     */
    private List<String> row(String what, boolean laser, double sim, double medianWall, double beforeWall) {
        boolean compared = !Double.isNaN(beforeWall);
        return List.of(what, String.valueOf(laser), String.format(Locale.ROOT, "%.0f", sim), String.valueOf(runs),
                String.format(Locale.ROOT, "%.4f", medianWall), String.format(Locale.ROOT, "%.1f", sim / medianWall),
                compared ? String.format(Locale.ROOT, "%.4f", beforeWall) : "",
                compared ? String.format(Locale.ROOT, "%.2f", beforeWall / medianWall) : "");
    }

    private static double median(double[] xs) {
        double[] s = xs.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
    }
}
