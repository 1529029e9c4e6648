package kbh.bench;

import java.awt.Color;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.function.DoubleUnaryOperator;

/**
 * What the hospital planner benchmark says about its rows: the target at 1,000 requests, how the time
 * grows between the two largest points against n log n and n^2, JPL beside swipl alone, and the growth plot
 * (growth-hospital.png).
 */
public final class HospitalReport {
    /** The target: 1,000 pending requests planned within this many ms through JPL. */
    public static final double TARGET_MS_AT_1000 = 10.0;

    /** The guide lines go through the first JPL point with at least this many requests. */
    private static final int GUIDE_FROM = 100;

    private static final Map<String, String> NAMES = Map.of("jpl", "KB Planner through JPL",
            "swipl", "swipl command alone", "java", "plain Java floor");

    private HospitalReport() {
    }

    /** @return the summary lines printed after the table */
    public static List<String> summary(List<HospitalBenchRow> rows) {
        List<String> out = new ArrayList<>();
        find(rows, HospitalPlannerBenchmark.PLAN, "jpl", 1000).ifPresent(r -> out.add(String.format(Locale.ROOT,
                "1000 requests, plan through JPL: median %.3f ms, p95 %.3f ms (%d reps; target <= %.0f ms: %s)",
                r.medianMs(), r.p95Ms(), r.reps(), TARGET_MS_AT_1000,
                r.medianMs() <= TARGET_MS_AT_1000 ? "met" : "not met")));
        for (String set : HospitalPlannerBenchmark.SETS) {
            for (String b : HospitalPlannerBenchmark.BACKENDS) {
                List<HospitalBenchRow> line = line(rows, set, b);
                if (line.size() >= 2) {
                    out.add(growth(line.get(line.size() - 2), line.get(line.size() - 1)));
                }
            }
        }
        for (String set : HospitalPlannerBenchmark.SETS) {
            List<HospitalBenchRow> jpl = line(rows, set, "jpl");
            if (!jpl.isEmpty()) {
                HospitalBenchRow j = jpl.get(jpl.size() - 1);
                find(rows, set, "swipl", j.requests()).ifPresent(s -> out.add(String.format(Locale.ROOT,
                        "largest point, %d requests, %s: JPL %.3f ms, swipl alone %.3f ms, JPL/swipl %.2f",
                        j.requests(), set, j.medianMs(), s.medianMs(), j.medianMs() / s.medianMs())));
            }
        }
        return out;
    }

    /** @return "growth of SET, BACKEND, from A to B requests: time xT (n log n xL, n^2 xQ), log-log slope S" */
    static String growth(HospitalBenchRow a, HospitalBenchRow b) {
        double n0 = a.requests();
        double n1 = b.requests();
        double t = b.medianMs() / a.medianMs();
        return String.format(Locale.ROOT, "growth of %s, %s, %d -> %d requests: time x%.1f (n log n x%.1f, "
                + "n^2 x%.1f), log-log slope %.2f", a.set(), a.backend(), a.requests(), b.requests(), t,
                n1 * Math.log(n1) / (n0 * Math.log(n0)), (n1 * n1) / (n0 * n0), Math.log(t) / Math.log(n1 / n0));
    }

    /** Draws growth-hospital.png: time against requests, log-log, a line per set and backend, with guides. */
    public static void writeChart(Path file, List<HospitalBenchRow> rows) {
        Chart c = new Chart("Hospital planner: growth in pending requests", "pending requests (log scale)",
                "planning time, median (ms, log scale)", true, true);
        for (String set : HospitalPlannerBenchmark.SETS) {
            for (String b : HospitalPlannerBenchmark.BACKENDS) {
                List<HospitalBenchRow> line = line(rows, set, b);
                if (!line.isEmpty()) {
                    c.add(NAMES.get(b) + ", " + set, line.stream()
                            .map(r -> new double[] {r.requests(), r.medianMs()}).toList());
                }
            }
        }
        List<HospitalBenchRow> jpl = line(rows, HospitalPlannerBenchmark.PLAN, "jpl");
        if (jpl.size() >= 2) {
            // At 10 requests the fixed cost of a call is most of the time: a guide through that point would
            // make any growth look slow. Anchor at the first point with 100 or more requests.
            HospitalBenchRow first = jpl.stream().filter(r -> r.requests() >= GUIDE_FROM).findFirst()
                    .orElse(jpl.get(0));
            double last = jpl.get(jpl.size() - 1).requests();
            String through = " (through the JPL plan point at " + first.requests() + " requests)";
            c.reference("reference n log n" + through,
                    guide(first.requests(), first.medianMs(), last, n -> n * Math.log(n)), Color.GRAY,
                    new float[] {8f, 5f});
            c.reference("reference n^2" + through,
                    guide(first.requests(), first.medianMs(), last, n -> n * n), Color.BLACK, new float[] {2f, 4f});
        }
        Chart.save(file, 760, 560, List.of(c));
    }

    private static List<double[]> guide(double x0, double y0, double x1, DoubleUnaryOperator f) {
        List<double[]> pts = new ArrayList<>();
        for (int i = 0; i <= 40; i++) {
            double x = x0 * Math.pow(x1 / x0, i / 40.0);
            pts.add(new double[] {x, y0 * f.applyAsDouble(x) / f.applyAsDouble(x0)});
        }
        return pts;
    }

    private static List<HospitalBenchRow> line(List<HospitalBenchRow> rows, String set, String backend) {
        return rows.stream().filter(r -> r.set().equals(set) && r.backend().equals(backend))
                .sorted(Comparator.comparingInt(HospitalBenchRow::requests)).toList();
    }

    private static Optional<HospitalBenchRow> find(List<HospitalBenchRow> rows, String set, String backend, int n) {
        return rows.stream().filter(r -> r.set().equals(set) && r.backend().equals(backend) && r.requests() == n)
                .findFirst();
    }
}
