package kbh.bench;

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
    public static final String HEADER = "set,persons,objects,rules,backend,reps,median_ms,p95_ms";

    /** @return the CSV line */
    public String csv() {
        return String.format(Locale.ROOT, "%s,%d,%d,%d,%s,%d,%.6f,%.6f", set, persons, objects, rules, backend, reps,
                medianMs, p95Ms);
    }
}
