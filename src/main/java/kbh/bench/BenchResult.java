package kbh.bench;

import java.util.List;
import java.util.Locale;

/**
 * One row of planner.csv: the time to produce a plan at one point of the sweep by one backend.
 *
 * @param set the policy set (confid, confid_urgent, all)
 * @param persons person facts (static EDB)
 * @param objects object facts (dynamic EDB)
 * @param rules IDB rules the set's goal reaches (counted from the loaded clauses)
 * @param backend jpl (KB Planner from Java), swipl (the swipl command alone) or java (plain Java floor)
 * @param reps timed runs after warm-up
 * @param medianMs median time of one plan, ms
 * @param p95Ms 95th percentile (nearest rank), ms
 */
public record BenchResult(String set, int persons, int objects, int rules, String backend, int reps,
        double medianMs, double p95Ms) {
    /** The CSV header. */
    public static final List<String> HEADER = List.of("set", "persons", "objects", "rules", "backend", "reps",
            "median_ms", "p95_ms");

    /** @return the CSV cells, the times in ms with six decimals */
    public List<String> cells() {
        return List.of(set, String.valueOf(persons), String.valueOf(objects), String.valueOf(rules), backend,
                String.valueOf(reps), String.format(Locale.ROOT, "%.6f", medianMs),
                String.format(Locale.ROOT, "%.6f", p95Ms));
    }
}
