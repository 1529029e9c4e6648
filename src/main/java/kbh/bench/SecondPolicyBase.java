package kbh.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;
import kbh.util.KbhHome;

/**
 * The jpl and swipl backends of the planner benchmark on a second office Policy-Base folder, run in a child
 * JVM: one JVM holds one Policy-Base, and office/ and office-scalable/ have the same module names. The child
 * runs the same grid, seed and sampler, each point through JPL and its own swipl driver side by side (as the
 * first folder's), and sends its rows back on stdout (lines {@code row,<planner.csv cells>}); every other
 * line it prints is progress, passed on to the log.
 */
final class SecondPolicyBase {
    private static final String ROW = "row,";

    private final Path dir;
    private final PlannerBenchmark.Grid grid;
    private final long seed;
    private final Sampler sampler;
    private final PrintWriter log;
    private final String swipl;

    /** @param swipl the swipl command, or null for the jpl backend alone */
    SecondPolicyBase(Path dir, PlannerBenchmark.Grid grid, long seed, Sampler sampler, PrintWriter log, String swipl) {
        this.swipl = swipl;
        this.dir = dir;
        this.grid = grid;
        this.seed = seed;
        this.sampler = sampler;
        this.log = log;
    }

    /** @return the child's jpl (and swipl) rows, in its order */
    List<BenchResult> run() {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-Dkbh.home=" + KbhHome.get()));
        String libPath = System.getProperty("java.library.path");
        if (libPath != null && !libPath.isEmpty()) {
            cmd.add("-Djava.library.path=" + libPath);
        }
        cmd.addAll(List.of("-cp", System.getProperty("java.class.path"), SecondPolicyBase.class.getName()));
        cmd.addAll(arguments());
        log.println("jpl on " + dir + " in a child JVM (one Policy-Base per JVM)");
        log.flush();
        List<BenchResult> out = new ArrayList<>();
        try {
            Process proc = new ProcessBuilder(cmd).redirectErrorStream(true).start();
            List<String> other = new ArrayList<>();
            try (BufferedReader r = new BufferedReader(
                    new InputStreamReader(proc.getInputStream(), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    if (line.startsWith(ROW)) {
                        out.add(BenchResult.parse(Arrays.asList(line.substring(ROW.length()).split(","))));
                    } else {
                        log.println(line);
                        log.flush();
                        other.add(line);
                    }
                }
            }
            int code = proc.waitFor();
            if (code != 0 || out.isEmpty()) {
                throw new IllegalStateException("the jpl benchmark of " + dir + " failed in its JVM (exit " + code
                        + "): " + String.join(" | ", other.subList(Math.max(0, other.size() - 3), other.size())));
            }
            return out;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot start a JVM for the jpl benchmark of " + dir, e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    /**
     * @return what {@link #main} reads: folder, seed, rooms, persons, objects, Fig. 5.4-2's EDBs, the sampler,
     *     the swipl command ("-" for none)
     */
    private List<String> arguments() {
        List<String> a = new ArrayList<>(List.of(dir.toString(), Long.toString(seed), Integer.toString(grid.rooms()),
                join(grid.persons()), join(grid.objects()),
                grid.idbEdbs().stream().map(e -> e[0] + "x" + e[1]).collect(Collectors.joining(","))));
        a.addAll(sampler.driverArgs());
        a.add(swipl == null ? "-" : swipl);
        return a;
    }

    private static String join(List<Integer> xs) {
        return xs.stream().map(String::valueOf).collect(Collectors.joining(","));
    }

    /** The child: runs the jpl (and swipl) backends on the folder and prints their rows. Not a user command. */
    public static void main(String[] args) {
        if (args.length != 14) {
            System.err.println("usage: SecondPolicyBase DIR SEED ROOMS PERSONS OBJECTS IDB_EDBS, the 7 sampler numbers,"
                    + " SWIPL (- for none)");
            System.exit(2);
        }
        List<int[]> edbs = new ArrayList<>();
        for (String e : args[5].split(",")) {
            String[] oP = e.split("x");
            edbs.add(new int[] {Integer.parseInt(oP[0]), Integer.parseInt(oP[1])});
        }
        PlannerBenchmark.Grid grid = new PlannerBenchmark.Grid(ints(args[3]), ints(args[4]), edbs,
                Integer.parseInt(args[2]));
        Sampler sampler = new Sampler(Integer.parseInt(args[6]), Double.parseDouble(args[7]),
                Integer.parseInt(args[8]), Double.parseDouble(args[9]), Double.parseDouble(args[10]),
                Integer.parseInt(args[11]), Integer.parseInt(args[12]));
        PrintWriter progress = new PrintWriter(System.out, true);
        PlannerBenchmark bench = new PlannerBenchmark(grid, Long.parseLong(args[1]), sampler,
                args[13].equals("-") ? null : args[13], progress, Path.of(args[0]));
        for (BenchResult r : bench.runJplBesideSwipl()) {
            progress.println(ROW + String.join(",", r.cells()));
        }
        progress.flush();
        System.exit(0);
    }

    private static List<Integer> ints(String csv) {
        return Arrays.stream(csv.split(",")).map(Integer::parseInt).toList();
    }
}
