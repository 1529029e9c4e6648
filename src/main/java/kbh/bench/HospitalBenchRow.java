package kbh.bench;

import java.util.List;
import java.util.Locale;

/**
 * One row of planner-hospital.csv: the time to plan the pending requests of one generated hospital by one
 * backend.
 *
 * @param set what is timed: plan (sorted_service_request/1 and service_plan/1) or plan_checked (the same
 *     after the refusal check of every request, as the hospital KB Planner plans)
 * @param requests pending requests (service_request/6 facts)
 * @param users user/5 facts
 * @param backend jpl (KB Planner from Java), swipl (the swipl command alone) or java (plain Java floor)
 * @param kb the Policy-Base folder's name that jpl and swipl ran; "-" for java
 * @param reps timed runs after warm-up
 * @param medianMs median time of one plan, ms
 * @param p95Ms 95th percentile (nearest rank), ms
 */
public record HospitalBenchRow(String set, int requests, int users, String backend, String kb, int reps,
        double medianMs, double p95Ms) {
    /** The CSV header. */
    public static final List<String> HEADER = List.of("set", "requests", "users", "backend", "kb", "reps",
            "median_ms", "p95_ms");

    /** @return the CSV cells, the times in ms with six decimals */
    public List<String> cells() {
        return List.of(set, String.valueOf(requests), String.valueOf(users), backend, kb, String.valueOf(reps),
                String.format(Locale.ROOT, "%.6f", medianMs), String.format(Locale.ROOT, "%.6f", p95Ms));
    }
}
