package kbh.cli;

import kbh.util.KbhHome;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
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
        description = "Run the office or hospital scenario headless on the simulated world and print its timeline.")
public final class ScenarioCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;
    @Mixin
    KbOptions kbOptions;
    @Mixin
    MemoryOptions memoryOptions;

    @Parameters(index = "0", arity = "0..1", paramLabel = "office|hospital",
            description = "The bundled scenario to run (default: hospital; not needed with --scenario).")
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
                : script.world() != null ? script.world() : KbhHome.worlds().resolve(script.kind() + ".world");
        if (kbOptions.kb == null && script.kb() != null) {
            kbOptions.kb = script.kb();
        }
        KBPlanner kb = kbOptions.load(script.kind());
        long wallStart = System.nanoTime();
        ScenarioResult result;
        try (kbh.memory.MemoryManager memory = memoryOptions.open()) {
            result = ScenarioRunner.run(script, kb, world, memory, traceMillis);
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

    private Path bundled() {
        String kind = which == null ? "hospital" : which;
        if (kind.equals("hospital")) {
            if (officeCase != null) {
                throw new IllegalArgumentException("--case is for the office scenario");
            }
            return KbhHome.worlds().resolve("scenarios/hospital.scenario");
        }
        if (kind.equals("office")) {
            String c = officeCase == null ? "3" : officeCase.toLowerCase(java.util.Locale.ROOT);
            if (!OfficeCases.NAMES.contains(c)) {
                throw new IllegalArgumentException("unknown case '" + officeCase + "': the thesis's office cases are "
                        + String.join(", ", OfficeCases.NAMES));
            }
            return KbhHome.worlds().resolve("scenarios/office-case" + c + ".scenario");
        }
        throw new IllegalArgumentException("unknown scenario '" + kind + "': say office or hospital, or give --scenario FILE");
    }
}
