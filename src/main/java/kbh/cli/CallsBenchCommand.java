package kbh.cli;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.function.IntToDoubleFunction;
import kbh.planner.CallCosts;
import kbh.planner.KBPlanner;
import kbh.util.KbhHome;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code kbh bench calls}: the fixed cost of one question to the Policy-Base, part by part, as ratios to the
 * hand-off to the Prolog thread measured in the same rounds (docs/performance.md, "The fixed cost of a call").
 */
@Command(name = "calls", mixinStandardHelpOptions = true,
        description = {"Time one question to the Policy-Base part by part: the hand-off to the Prolog thread, JPL's"
                + " query on it, the goal inside Prolog, the KB Planner's whole path; and the deadline of"
                + " library(time) against KBH's watchdog inside Prolog.",
                "Each round times every part over --calls calls in a row, the parts in turn; the table gives the"
                + " median of the rounds, microseconds a call, and each as a ratio to the hand-off's median."})
public final class CallsBenchCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--calls", defaultValue = "2000", description = "Calls in a row per part and round (default:"
            + " ${DEFAULT-VALUE}).")
    int calls;

    @Option(names = "--rounds", defaultValue = "7", description = "Rounds (default: ${DEFAULT-VALUE}).")
    int rounds;

    @Override
    public Integer call() {
        PrintWriter pw = spec.commandLine().getOut();
        if (calls < 1 || calls > 1_000_000 || rounds < 1 || rounds > 100) {
            spec.commandLine().getErr().println("kbh: --calls must be 1 to 1,000,000 and --rounds 1 to 100");
            return ExitCodes.BAD_INPUT;
        }
        CallCosts costs = new CallCosts(new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT));
        Map<String, IntToDoubleFunction> parts = new LinkedHashMap<>();
        parts.put("hand-off to the Prolog thread and back (the floor)", costs::handOff);
        parts.put("JPL: query true, on the Prolog thread", costs::jplTrue);
        parts.put("inside Prolog: true", n -> costs.inside(CallCosts.Inside.TRUE, n));
        parts.put("KB Planner: once(true)", costs::plannerTrue);
        parts.put("inside Prolog: the bundled office's delivery list", n -> costs.inside(CallCosts.Inside.PLAN, n));
        parts.put("KB Planner: the bundled office's delivery list", costs::plannerPlan);
        parts.put("inside Prolog: call_with_time_limit(60, true)", n -> costs.inside(CallCosts.Inside.TIME_LIMIT, n));
        parts.put("inside Prolog: KBH's deadline around true", n -> costs.inside(CallCosts.Inside.KBH_DEADLINE, n));
        parts.values().forEach(p -> p.applyAsDouble(Math.min(calls, 500))); // warm-up: the JIT, Prolog's indexes
        Map<String, double[]> seen = new LinkedHashMap<>();
        parts.keySet().forEach(k -> seen.put(k, new double[rounds]));
        String loadBefore = Load.now();
        for (int r = 0; r < rounds; r++) {
            List<String> order = new ArrayList<>(parts.keySet());
            if (r % 2 == 1) {
                java.util.Collections.reverse(order); // no part always runs first in a round, or last
            }
            for (String k : order) {
                seen.get(k)[r] = parts.get(k).applyAsDouble(calls);
            }
        }
        double floor = median(seen.values().iterator().next());
        pw.printf(Locale.ROOT, "kbh bench calls --calls %d --rounds %d (load %s before, %s after)%n", calls, rounds,
                loadBefore, Load.now());
        pw.printf(Locale.ROOT, "%-56s %12s %14s%n", "part", "us a call", "x hand-off");
        seen.forEach((k, v) -> pw.printf(Locale.ROOT, "%-56s %12.3f %14.2f%n", k, median(v), median(v) / floor));
        pw.flush();
        return ExitCodes.OK;
    }

    private static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
    }

    /** The load average, as /proc/loadavg gives its first three figures, or "unknown". */
    private static final class Load {
        static String now() {
            try {
                String[] f = java.nio.file.Files.readString(java.nio.file.Path.of("/proc/loadavg")).split(" ");
                return f[0] + " " + f[1] + " " + f[2];
            } catch (java.io.IOException | RuntimeException e) {
                return "unknown";
            }
        }
    }
}
