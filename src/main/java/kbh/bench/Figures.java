package kbh.bench;

import kbh.planner.PolicySet;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.DoubleUnaryOperator;

/** Draws the benchmark's figures: fig-5.4-1.png, fig-5.4-2.png and growth.png. */
public final class Figures {
    private static final Map<String, String> BACKEND_NAMES = Map.of("jpl", "KB Planner through JPL",
            "swipl", "swipl command alone", "java", "plain Java floor");

    private Figures() {
    }

    /**
     * Writes the three PNG files into a folder.
     *
     * @param idbEdbs Fig. 5.4-2's EDBs as {objects, persons}
     * @param rooms rooms per office (for the EDB size label)
     */
    public static void write(Path dir, List<BenchResult> results, List<int[]> idbEdbs, int rooms) {
        List<Chart> edb = new ArrayList<>();
        List<Chart> idb = new ArrayList<>();
        for (String b : PlannerBenchmark.BACKENDS) {
            List<BenchResult> rs = results.stream().filter(r -> r.backend().equals(b)).toList();
            if (rs.isEmpty()) {
                continue;
            }
            edb.add(byPersons("Fig. 5.4-1: " + BACKEND_NAMES.get(b), rs));
            Chart c = new Chart("Fig. 5.4-2: " + BACKEND_NAMES.get(b), "IDB rules reached by the goal",
                    "planning time, median (ms)", false, false);
            for (int[] e : idbEdbs) {
                List<double[]> pts = new ArrayList<>();
                for (BenchResult r : rs) {
                    if (r.objects() == e[0] && r.persons() == e[1]) {
                        pts.add(new double[] {r.rules(), r.medianMs()});
                    }
                }
                c.add("EDB " + (e[0] + e[1] + rooms) + " (" + e[0] + " obj, " + e[1] + " pers, " + rooms
                        + " rooms)", pts);
            }
            idb.add(c);
        }
        Chart.save(dir.resolve("fig-5.4-1.png"), 620, 500, edb);
        Chart.save(dir.resolve("fig-5.4-2.png"), 620, 500, idb);

        List<BenchResult> jpl = results.stream()
                .filter(r -> r.backend().equals("jpl") && r.set().equals(PolicySet.ALL.label())).toList();
        Chart left = byPersons("Growth in persons (JPL, all policies)", jpl);
        addReferences(left, seriesBy(jpl, true));
        Chart right = new Chart("Growth in objects (JPL, all policies)", "delivery objects (object facts, log scale)",
                "planning time, median (ms, log scale)", true, true);
        Map<Integer, List<double[]>> byP = seriesBy(jpl, false);
        byP.values().removeIf(pts -> pts.size() < 2);
        byP.forEach((p, pts) -> right.add(p + " persons", pts));
        addReferences(right, byP);
        Chart.save(dir.resolve("growth.png"), 680, 540, List.of(left, right));
    }

    private static Chart byPersons(String title, List<BenchResult> rs) {
        Chart c = new Chart(title, "persons (person facts, log scale)", "planning time, median (ms, log scale)",
                true, true);
        seriesBy(rs.stream().filter(r -> r.set().equals(PolicySet.ALL.label())).toList(), true)
                .forEach((o, pts) -> c.add(o + " objects", pts));
        return c;
    }

    /** @return series keyed by objects (x = persons) or by persons (x = objects) */
    private static Map<Integer, List<double[]>> seriesBy(List<BenchResult> rs, boolean xPersons) {
        Map<Integer, List<double[]>> m = new TreeMap<>();
        for (BenchResult r : rs) {
            m.computeIfAbsent(xPersons ? r.objects() : r.persons(), k -> new ArrayList<>())
                    .add(new double[] {xPersons ? r.persons() : r.objects(), r.medianMs()});
        }
        // Fig. 5.4-2's extra EDBs that are not on the grid would be lone dots: leave them out.
        m.values().removeIf(pts -> pts.size() < 2);
        return m;
    }

    /** n log n and n^2 lines through the first point of the last (largest) series. */
    private static void addReferences(Chart c, Map<Integer, List<double[]>> series) {
        if (series.isEmpty()) {
            return;
        }
        List<double[]> last = new ArrayList<>(((TreeMap<Integer, List<double[]>>) series).lastEntry().getValue());
        last.sort((a, b) -> Double.compare(a[0], b[0]));
        if (last.size() < 2) {
            return;
        }
        double x0 = last.get(0)[0];
        double y0 = last.get(0)[1];
        double x1 = last.get(last.size() - 1)[0];
        c.reference("reference n log n (through first point of top line)", ref(x0, y0, x1, n -> n * Math.log(n)),
                java.awt.Color.GRAY, new float[] {8f, 5f});
        c.reference("reference n^2 (through the same point)", ref(x0, y0, x1, n -> n * n), java.awt.Color.BLACK,
                new float[] {2f, 4f});
    }

    private static List<double[]> ref(double x0, double y0, double x1, DoubleUnaryOperator f) {
        List<double[]> pts = new ArrayList<>();
        for (int i = 0; i <= 40; i++) {
            double x = x0 * Math.pow(x1 / x0, i / 40.0);
            pts.add(new double[] {x, y0 * f.applyAsDouble(x) / f.applyAsDouble(x0)});
        }
        return pts;
    }
}
