package kbh.cli;

import kbh.util.KbhHome;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.planner.SettingFolder;
import java.util.List;
import java.util.concurrent.Callable;
import kbh.planner.KBPlanner;
import kbh.scenario.PoseTrace;
import kbh.scenario.ScenarioRunner;
import kbh.scenario.ScenarioFileException;
import kbh.scenario.ScenarioResult;
import kbh.scenario.ScenarioScript;
import kbh.scenario.ScenarioText;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code kbh scenario}: runs a whole scenario headless and prints its timeline (Table 5.3.4-1). */
@Command(name = "scenario", mixinStandardHelpOptions = true,
        description = "Run a setting's scenario (a bundled setting's name, or a scenario file) headless on the simulated world and print its timeline.")
public final class ScenarioCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;
    @Mixin
    KbOptions kbOptions;
    @Mixin
    MemoryOptions memoryOptions;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SETTING",
            description = "The bundled setting whose scenario to run: a folder of src/main/prolog/ with a"
                + " kbh_setting.P (hospital, office, ...; default: hospital; not needed with --scenario), or a"
                + " bundled scenario of worlds/scenarios/ by its name (hospital-fleet).")
    String which;

    @Option(names = "--case", paramLabel = "CASE", description = "Office: the thesis's case 1a, 1b, 2 or 3 (default 3).")
    String officeCase;

    @Option(names = "--scenario", paramLabel = "FILE", description = "Run your own scenario file (format: worlds/README.md).")
    Path scenarioFile;

    @Option(names = "--world", paramLabel = "FILE", description = "World file (default: the scenario's, or the bundled one).")
    Path worldFile;

    @Option(names = "--json", description = "Write the whole trace as JSON lines; the last line holds the robot's"
            + " pose every --trace-every seconds.")
    boolean json;

    @Option(names = "--trace-every", paramLabel = "SECONDS", description = "Simulated seconds between two poses of"
            + " --json's trace (default 1; 0.05 to 3600).")
    String traceEvery;

    @Option(names = "--png", paramLabel = "FILE", description = "Draw the robot's path and the events on the map.")
    Path png;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        if (traceEvery != null && !json) {
            throw new IllegalArgumentException("--trace-every sets the interval of --json's pose trace; add --json");
        }
        long traceMillis = traceEvery == null ? PoseTrace.DEFAULT_MILLIS : PoseTrace.checkedMillis(traceEvery);
        Path file = scenarioFile != null ? scenarioFile : bundled();
        if (!Files.isRegularFile(file)) {
            throw new ScenarioFileException(file + ": scenario file not found");
        }
        ScenarioScript script = ScenarioScript.read(file);
        if (which != null && scenarioFile != null && !which.equals(script.kind())) {
            throw new IllegalArgumentException("you said '" + which + "' but " + file.getFileName() + " is a "
                    + script.kind() + " scenario; leave out the word or give a " + which + " scenario file");
        }
        Path world = worldFile != null ? worldFile
                : script.world() != null ? script.world() : script.folder().worldFile();
        KBPlanner kb = kbOptions.load(script.folder().dir()); // --kb, or the scenario's kb line, or its setting's
        long wallStart = System.nanoTime();
        ScenarioResult result;
        try (kbh.memory.MemoryManager memory = memoryOptions.open()) {
            boolean fleet = kbh.world.WorldModel.load(world).robots().size() > 1;
            result = fleet ? kbh.scenario.FleetScenarioRunner.run(script, kb, world, memory)
                    : ScenarioRunner.run(script, kb, world, memory, traceMillis);
        }
        double wallSeconds = (System.nanoTime() - wallStart) / 1e9;
        out.print(json ? ScenarioText.jsonLines(result) : ScenarioText.table(result));
        out.flush();
        if (png != null) {
            try {
                java.util.List<String> legend = ScenarioText.drawPng(result, png);
                spec.commandLine().getErr().println("kbh: drew " + png + "; its numbered markers:");
                legend.forEach(line -> spec.commandLine().getErr().println("  " + line));
            } catch (java.io.IOException e) {
                spec.commandLine().getErr().println("kbh: cannot write " + png + ": " + kbh.util.TextFiles.why(e));
                return ExitCodes.BAD_INPUT;
            }
        }
        double simSeconds = result.finalPose().time();
        System.out.flush();
        spec.commandLine().getErr().printf("kbh: %.1f s simulated in %.2f s wall time (%.0fx real time)%n",
                simSeconds, wallSeconds, simSeconds / Math.max(wallSeconds, 1e-9));
        return result.completed() && !result.refused() ? ExitCodes.OK : ExitCodes.REJECTED;
    }

    /**
     * The bundled scenario of a setting: worlds/scenarios/NAME.scenario, or, for a setting whose scenarios are
     * cases (the thesis's office cases), NAME-caseC.scenario for --case C (default: the last case).
     */
    private Path bundled() {
        String kind = which == null ? SettingFolder.DEFAULT : which;
        Path named = KbhHome.worlds().resolve("scenarios/" + kind + ".scenario");
        if (!SettingFolder.bundledNames().contains(kind) && kind.matches("[A-Za-z0-9-]+") && Files.isRegularFile(named)) {
            return named; // a bundled scenario of its own name (hospital-fleet), not a setting's
        }
        if (!SettingFolder.bundledNames().contains(kind)) {
            throw new IllegalArgumentException("unknown scenario '" + kind + "': say one of "
                    + String.join(", ", SettingFolder.bundledNames()) + ", or give --scenario FILE");
        }
        Path own = KbhHome.worlds().resolve("scenarios/" + kind + ".scenario");
        List<String> cases = cases(kind);
        if (cases.isEmpty() || (officeCase == null && Files.isRegularFile(own))) {
            if (officeCase != null) {
                throw new IllegalArgumentException("--case is for a setting whose scenarios are cases (" + kind
                        + " has one scenario, " + own.getFileName() + ")");
            }
            return own;
        }
        String c = officeCase == null ? cases.get(cases.size() - 1) : officeCase.toLowerCase(java.util.Locale.ROOT);
        if (!cases.contains(c)) {
            throw new IllegalArgumentException("unknown case '" + officeCase + "': the " + kind + " cases are "
                    + String.join(", ", cases));
        }
        return KbhHome.worlds().resolve("scenarios/" + kind + "-case" + c + ".scenario");
    }

    /** @return the cases of a setting's bundled scenarios (NAME-caseC.scenario), in order: office's 1a, 1b, 2, 3 */
    private static List<String> cases(String kind) {
        String prefix = kind + "-case";
        try (java.util.stream.Stream<Path> s = Files.list(KbhHome.worlds().resolve("scenarios"))) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.startsWith(prefix) && n.endsWith(".scenario"))
                    .map(n -> n.substring(prefix.length(), n.length() - ".scenario".length())).sorted().toList();
        } catch (java.io.IOException e) {
            return List.of();
        }
    }
}
