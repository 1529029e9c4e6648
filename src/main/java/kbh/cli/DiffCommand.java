package kbh.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import kbh.planner.SettingFolder;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code kbh diff --kb A --kb B}: what a change of the Policy-Base changes. A knowledge-base administrator who
 * ranks senior nurses above nurses, or rewrites the office's sorts to be faster, sees which plans now differ and
 * why: random sets of requests, drawn from the people, services and places the folders know, are planned under
 * both folders by the planners KBH plans with, one child process a folder (SWI-Prolog holds one Policy-Base per
 * process), and compared policy question by policy question.
 */
@Command(name = "diff", mixinStandardHelpOptions = true,
        description = "Plan the same random request sets under two Policy-Base folders and show where the plans"
                + " differ, and why (exit 0: none differ, 1: some do).")
public final class DiffCommand implements Callable<Integer> {
    /** The bounds of --cases: at least one set; the upper bound keeps a mistyped number from running for hours. */
    static final int MIN_CASES = 1;
    static final int MAX_CASES = 100_000;

    @Spec
    CommandSpec spec;
    @Option(names = "--kb", paramLabel = "DIR", required = true,
            description = "A Policy-Base folder; give it twice: --kb A --kb B (the folder before and after a change).")
    List<Path> kbs = new ArrayList<>();
    @Option(names = "--cases", paramLabel = "N", defaultValue = "1000",
            description = "How many random sets to plan, " + MIN_CASES + " to " + MAX_CASES
                    + " (default: ${DEFAULT-VALUE}).")
    int cases;
    @Option(names = "--seed", paramLabel = "S", defaultValue = "1",
            description = "Seed of the random sets: the same seed gives the same sets (default: ${DEFAULT-VALUE}).")
    long seed;
    @Option(names = "--show", paramLabel = "K", defaultValue = "3",
            description = "How many differences to print in full, 0 or more (default: ${DEFAULT-VALUE}).")
    int show;
    @Option(names = "--time-limit", paramLabel = "MS", defaultValue = "2000",
            description = "Time limit of one planning query in milliseconds (default: ${DEFAULT-VALUE}).")
    long timeLimitMs;

    @Override
    public Integer call() throws IOException {
        check();
        SettingFolder a = SettingFolder.read(kbs.get(0));
        SettingFolder b = SettingFolder.read(kbs.get(1));
        if (a.contract() != b.contract()) {
            throw new IllegalArgumentException("the two folders follow different planning contracts: A ("
                    + kbs.get(0) + ") plans " + a.contract().word() + ", B (" + kbs.get(1) + ") plans "
                    + b.contract().word() + " (" + SettingFolder.FILE + ", planning_contract/1); kbh diff compares"
                    + " two Policy-Bases of one contract");
        }
        boolean objects = a.contract() == SettingFolder.Contract.OBJECTS;
        try (PlannerChild childA = PlannerChild.start("A", kbs.get(0), timeLimitMs);
                PlannerChild childB = PlannerChild.start("B", kbs.get(1), timeLimitMs)) {
            DiffCases gen = new DiffCases(seed, knowledge(childA), knowledge(childB));
            String missing = objects ? gen.missingForObjects() : gen.missingForRequests();
            if (missing != null) {
                throw new IllegalArgumentException("neither folder knows any " + missing + ": kbh diff has nothing"
                        + " to draw request sets from");
            }
            List<DiffMessages.Case> sets = new ArrayList<>();
            for (int i = 1; i <= cases; i++) {
                sets.add(objects ? gen.objects(i) : gen.requests(i));
            }
            List<String> lines = sets.stream().map(DiffMessages::write).toList();
            childA.send(lines);
            childB.send(lines);
            DiffReport report = new DiffReport(objects, show);
            for (DiffMessages.Case c : sets) {
                report.add(c, answer(childA, c), answer(childB, c));
            }
            report.print(spec.commandLine().getOut(), cases, seed, kbs.get(0), kbs.get(1));
            return report.differing() == 0 ? ExitCodes.OK : ExitCodes.DIFFERENT;
        }
    }

    /** Every number a person gives is checked before anything starts. */
    private void check() {
        String bad = kbs.size() != 2 ? "give --kb twice, the two folders to compare (--kb A --kb B), not "
                + kbs.size() + " time" + (kbs.size() == 1 ? "" : "s")
                : cases < MIN_CASES || cases > MAX_CASES ? "--cases must be from " + MIN_CASES + " to " + MAX_CASES
                        + ", not " + cases
                : show < 0 ? "--show must be 0 or more, not " + show
                : kbh.planner.KBPlanner.timeLimitProblem("--time-limit", timeLimitMs);
        if (bad != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), bad);
        }
    }

    private static DiffMessages.Knowledge knowledge(PlannerChild child) {
        return read(child, child.next(PlannerChild.START, "what its folder knows"), DiffMessages.Knowledge.class);
    }

    private DiffMessages.Answer answer(PlannerChild child, DiffMessages.Case c) {
        String what = "set " + c.number();
        DiffMessages.Answer a = read(child, child.next(Duration.ofMillis(timeLimitMs).plus(PlannerChild.ANSWER_SLACK),
                what), DiffMessages.Answer.class);
        if (a.error() != null) {
            throw new PlannerChild.Failure(child.name() + " could not plan " + what + " (seed " + seed + "): "
                    + a.error());
        }
        return a;
    }

    private static <T> T read(PlannerChild child, String line, Class<T> type) {
        try {
            return DiffMessages.read(line, type);
        } catch (IllegalArgumentException e) {
            throw new PlannerChild.Failure(child.name() + " wrote " + e.getMessage());
        }
    }
}
