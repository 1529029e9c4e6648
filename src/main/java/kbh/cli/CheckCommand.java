package kbh.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import kbh.planner.SettingFolder;
import kbh.planner.check.CheckReport;
import kbh.planner.check.Finding;
import kbh.planner.check.PolicyBaseChecker;
import kbh.util.KbhHome;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code kbh check}: what a knowledge-base administrator runs after editing a Policy-Base folder, before the staff
 * meet the slips (a typo in a fact's name, an is-a or rank cycle, a rule that loops, a category the access rules
 * forget, a clause without its '.'). One line per finding, as a compiler's; exit 1 on errors.
 */
@Command(name = "check", mixinStandardHelpOptions = true,
        description = "Check Policy-Base folders for a KB administrator's slips: FILE:LINE: error|warning: message.")
public final class CheckCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--kb", paramLabel = "DIR",
            description = "Policy-Base folder to check (repeatable; default: every bundled folder and example).")
    List<Path> kbs = new ArrayList<>();

    @Option(names = "--time-limit", paramLabel = "MS", defaultValue = "2000",
            description = "How long each exported goal may run before it counts as a loop (default: ${DEFAULT-VALUE}).")
    long timeLimitMs;

    @Override
    public Integer call() throws InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        String bad = kbh.planner.KBPlanner.timeLimitProblem("--time-limit", timeLimitMs);
        if (bad != null) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), bad);
        }
        List<Path> dirs = kbs.isEmpty() ? bundled() : kbs;
        for (Path dir : dirs) {
            if (!Files.isDirectory(dir)) {
                throw new IllegalArgumentException("no Policy-Base folder at " + dir);
            }
        }
        long errors = 0;
        long warnings = 0;
        for (Path dir : dirs) {
            CheckReport r = PolicyBaseChecker.check(dir, Duration.ofMillis(timeLimitMs));
            r.findings().forEach(f -> out.println(f.format(dir)));
            out.println(Finding.shown(dir) + ": " + r.counts() + " (" + r.modules() + " modules)");
            errors += r.errors();
            warnings += r.warnings();
        }
        if (dirs.size() > 1) {
            out.println(dirs.size() + " folders: " + CheckReport.counts(errors, warnings));
        }
        out.flush();
        return errors > 0 ? ExitCodes.CHECK_ERRORS : ExitCodes.OK;
    }

    /**
     * @return every Policy-Base folder KBH ships: the folders of src/main/prolog/ and of its examples/ that have a
     *     kbh_setting.P or are overlays (a kbh_folder.P), by name
     */
    static List<Path> bundled() {
        List<Path> dirs = new ArrayList<>();
        Path root = KbhHome.get().resolve("src/main/prolog");
        for (Path parent : List.of(root, root.resolve("examples"))) {
            try (Stream<Path> s = Files.list(parent)) {
                s.filter(d -> Files.isRegularFile(d.resolve(SettingFolder.FILE))
                        || Files.isRegularFile(d.resolve(kbh.planner.PolicyFiles.OVERLAY_FILE))).sorted()
                        .forEach(dirs::add);
            } catch (IOException e) {
                // no examples folder: the bundled settings alone
            }
        }
        return dirs;
    }
}
