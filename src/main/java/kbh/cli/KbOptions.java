package kbh.cli;

import kbh.util.KbhHome;
import java.nio.file.Path;
import java.time.Duration;
import kbh.planner.KBPlanner;
import picocli.CommandLine.Option;

/** Options shared by every command that plans: which Policy-Base, and how long a query may run. */
public final class KbOptions {
    @Option(names = "--kb", paramLabel = "DIR",
            description = "Policy-Base folder of .P modules (default: the bundled one of the scenario).")
    Path kb;

    @Option(names = "--time-limit", paramLabel = "MS", defaultValue = "2000",
            description = "Time limit of one planning query in milliseconds (default: ${DEFAULT-VALUE}).")
    long timeLimitMs;

    /**
     * @param scenario a bundled setting's name, e.g. "hospital"
     * @return a KB Planner loaded with the chosen Policy-Base: --kb, or the setting's bundled folder
     */
    public KBPlanner load(String scenario) {
        return load(KbhHome.policyBase(scenario));
    }

    /** @return a KB Planner loaded with --kb, or else with the given folder */
    public KBPlanner load(Path bundled) {
        Path dir = kb != null ? kb : bundled;
        return new KBPlanner(dir, Duration.ofMillis(timeLimitMs));
    }
}
