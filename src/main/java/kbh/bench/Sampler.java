package kbh.bench;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.function.LongSupplier;

/**
 * Adaptive repetition for one benchmark point: warm up, then repeat until
 * enough runs and enough time, with a cap for the very slow points. The
 * swipl driver (src/main/prolog/bench/bench_planner.pl) applies the same rule.
 *
 * @param warmReps warm-up runs (or warmSeconds, whichever ends first; at least one)
 * @param warmSeconds warm-up time
 * @param minReps stop after at least this many runs ...
 * @param minSeconds ... once this much time has passed
 * @param maxSeconds or once this much time has passed and floorReps runs are done
 * @param floorReps the fewest runs of any point
 * @param maxReps never more runs than this
 */
public record Sampler(int warmReps, double warmSeconds, int minReps, double minSeconds, double maxSeconds,
        int floorReps, int maxReps) {

    /** Timings of one point. */
    public record Timing(int reps, double medianMs, double p95Ms) {
    }

    /** The full run's budget: 30 runs and 0.5 s per point, at most 10 s beyond 3 runs. */
    public static Sampler full() {
        return new Sampler(10, 1.0, 30, 0.5, 10.0, 3, 100_000);
    }

    /** The quick run's budget. */
    public static Sampler quick() {
        return new Sampler(5, 0.2, 30, 0.1, 1.0, 3, 100_000);
    }

    /** A tiny budget for tests: 2 runs. */
    public static Sampler tiny() {
        return new Sampler(1, 0.0, 2, 0.0, 0.0, 2, 2);
    }

    /** @return the arguments the swipl driver takes, in its order */
    public List<String> driverArgs() {
        return List.of(Integer.toString(warmReps), Double.toString(warmSeconds), Integer.toString(minReps),
                Double.toString(minSeconds), Double.toString(maxSeconds), Integer.toString(floorReps),
                Integer.toString(maxReps));
    }

    /**
     * Times one point.
     *
     * @param oneRun runs the work once and returns its duration in nanoseconds
     */
    public Timing measure(LongSupplier oneRun) {
        long w0 = System.nanoTime();
        for (int i = 0; ; i++) {
            oneRun.getAsLong();
            if (i + 1 >= warmReps || (System.nanoTime() - w0) / 1e9 >= warmSeconds) {
                break;
            }
        }
        List<Double> ms = new ArrayList<>();
        long t0 = System.nanoTime();
        while (true) {
            ms.add(oneRun.getAsLong() / 1e6);
            int n = ms.size();
            double e = (System.nanoTime() - t0) / 1e9;
            if ((n >= minReps && e >= minSeconds) || (e >= maxSeconds && n >= floorReps) || n >= maxReps) {
                break;
            }
        }
        return summarize(ms);
    }

    /** @return reps, median and nearest-rank 95th percentile of the durations */
    public static Timing summarize(List<Double> ms) {
        List<Double> s = new ArrayList<>(ms);
        Collections.sort(s);
        int n = s.size();
        double median = n % 2 == 1 ? s.get(n / 2) : (s.get(n / 2 - 1) + s.get(n / 2)) / 2;
        int rank = Math.max(1, (int) Math.ceil(0.95 * n));
        return new Timing(n, median, s.get(rank - 1));
    }
}
