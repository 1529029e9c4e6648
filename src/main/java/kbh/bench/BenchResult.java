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
 * @param kb the Policy-Base folder's name that jpl and swipl ran (office, office-scalable, ...); "-" for java
 * @param reps timed runs after warm-up
 * @param medianMs median time of one plan, ms
 * @param p95Ms 95th percentile (nearest rank), ms
 */
public record BenchResult(String set, int persons, int objects, int rules, String backend, String kb, int reps,
        double medianMs, double p95Ms) {
    /** The CSV header. */
    public static final List<String> HEADER = List.of("set", "persons", "objects", "rules", "backend", "kb", "reps",
            "median_ms", "p95_ms");

    /** The kb of the plain Java floor, which runs no Policy-Base. */
    public static final String NO_KB = "-";

    /** @return the CSV cells, the times in ms with six decimals */
    public List<String> cells() {
        return List.of(set, String.valueOf(persons), String.valueOf(objects), String.valueOf(rules), backend, kb,
                String.valueOf(reps), String.format(Locale.ROOT, "%.6f", medianMs),
                String.format(Locale.ROOT, "%.6f", p95Ms));
    }

    /** @return the row of {@link #cells()} read back (the child JVM of a second Policy-Base sends its rows so) */
    public static BenchResult parse(List<String> cells) {
        if (cells.size() != HEADER.size()) {
            throw new IllegalArgumentException("expected " + HEADER.size() + " cells, got " + cells);
        }
        return new BenchResult(cells.get(0), Integer.parseInt(cells.get(1)), Integer.parseInt(cells.get(2)),
                Integer.parseInt(cells.get(3)), cells.get(4), cells.get(5), Integer.parseInt(cells.get(6)),
                Double.parseDouble(cells.get(7)), Double.parseDouble(cells.get(8)));
    }
}
