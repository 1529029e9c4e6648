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
            for (String kb : kbs(results, b)) {
                List<BenchResult> rs = results.stream().filter(r -> r.backend().equals(b) && r.kb().equals(kb))
                        .toList();
                String name = BACKEND_NAMES.get(b) + (kb.equals(BenchResult.NO_KB) ? "" : ", " + kb);
                edb.add(byPersons("Fig. 5.4-1: " + name, rs));
                Chart c = new Chart("Fig. 5.4-2: " + name, "IDB rules reached by the goal",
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
        }
        Chart.save(dir.resolve("fig-5.4-1.png"), 620, 500, edb);
        Chart.save(dir.resolve("fig-5.4-2.png"), 620, 500, idb);
        Chart.save(dir.resolve("growth.png"), 680, 540, growth(results));
    }

    /** @return the Policy-Base folders a backend ran, in the order of the results (the measured one first) */
    private static List<String> kbs(List<BenchResult> results, String backend) {
        return results.stream().filter(r -> r.backend().equals(backend)).map(BenchResult::kb).distinct().toList();
    }

    /**
     * Time against persons and against objects through JPL. With one Policy-Base folder, a line per object
     * (person) count; with two, the largest count's line of each folder, a dashed n log n line through the
     * first point of the last folder's line (office-scalable) and a dotted n^2 line through the first
     * folder's (office, the thesis's text).
     */
    private static List<Chart> growth(List<BenchResult> results) {
        List<String> kbs = kbs(results, "jpl");
        Chart left = new Chart("Growth in persons (JPL, all policies)", "persons (person facts, log scale)",
                "planning time, median (ms, log scale)", true, true);
        Chart right = new Chart("Growth in objects (JPL, all policies)", "delivery objects (object facts, log scale)",
                "planning time, median (ms, log scale)", true, true);
        List<TreeMap<Integer, List<double[]>>> byObjects = new ArrayList<>();
        List<TreeMap<Integer, List<double[]>>> byPersons = new ArrayList<>();
        for (String kb : kbs) {
            List<BenchResult> jpl = results.stream().filter(r -> r.backend().equals("jpl") && r.kb().equals(kb)
                    && r.set().equals(PolicySet.ALL.label())).toList();
            TreeMap<Integer, List<double[]>> o = seriesBy(jpl, true);
            TreeMap<Integer, List<double[]>> p = seriesBy(jpl, false);
            if (kbs.size() > 1) {
                o = top(o);
                p = top(p);
            }
            String prefix = kbs.size() > 1 ? kb + ", " : "";
            o.forEach((n, pts) -> left.add(prefix + n + " objects", pts));
            p.forEach((n, pts) -> right.add(prefix + n + " persons", pts));
            byObjects.add(o);
            byPersons.add(p);
        }
        if (!kbs.isEmpty()) {
            addReferences(left, byObjects.get(byObjects.size() - 1), byObjects.get(0), kbs.size() > 1);
            addReferences(right, byPersons.get(byPersons.size() - 1), byPersons.get(0), kbs.size() > 1);
        }
        return List.of(left, right);
    }

    private static TreeMap<Integer, List<double[]>> top(TreeMap<Integer, List<double[]>> series) {
        TreeMap<Integer, List<double[]>> t = new TreeMap<>();
        if (!series.isEmpty()) {
            t.put(series.lastKey(), series.lastEntry().getValue());
        }
        return t;
    }

    private static Chart byPersons(String title, List<BenchResult> rs) {
        Chart c = new Chart(title, "persons (person facts, log scale)", "planning time, median (ms, log scale)",
                true, true);
        seriesBy(rs.stream().filter(r -> r.set().equals(PolicySet.ALL.label())).toList(), true)
                .forEach((o, pts) -> c.add(o + " objects", pts));
        return c;
    }

    /** @return series keyed by objects (x = persons) or by persons (x = objects) */
    private static TreeMap<Integer, List<double[]>> seriesBy(List<BenchResult> rs, boolean xPersons) {
        TreeMap<Integer, List<double[]>> m = new TreeMap<>();
        for (BenchResult r : rs) {
            m.computeIfAbsent(xPersons ? r.objects() : r.persons(), k -> new ArrayList<>())
                    .add(new double[] {xPersons ? r.persons() : r.objects(), r.medianMs()});
        }
        // Fig. 5.4-2's extra EDBs that are not on the grid would be lone dots: leave them out.
        m.values().removeIf(pts -> pts.size() < 2);
        return m;
    }

    /**
     * A dashed n log n line through the first point of the top line of nLogN's series, and a dotted n^2 line
     * through the first point of the top line of square's (the same series when one folder is measured).
     */
    private static void addReferences(Chart c, TreeMap<Integer, List<double[]>> nLogN,
            TreeMap<Integer, List<double[]>> square, boolean twoFolders) {
        reference(c, nLogN, n -> n * Math.log(n), "reference n log n (through the first point of "
                + (twoFolders ? "the last folder's line)" : "the top line)"), java.awt.Color.GRAY, new float[] {8f, 5f});
        reference(c, square, n -> n * n, "reference n^2 (through the first point of "
                + (twoFolders ? "the first folder's line)" : "the top line)"), java.awt.Color.BLACK, new float[] {2f, 4f});
    }

    private static void reference(Chart c, TreeMap<Integer, List<double[]>> series, DoubleUnaryOperator f,
            String name, java.awt.Color color, float[] dash) {
        if (series.isEmpty()) {
            return;
        }
        List<double[]> last = new ArrayList<>(series.lastEntry().getValue());
        last.sort((a, b) -> Double.compare(a[0], b[0]));
        if (last.size() < 2) {
            return;
        }
        c.reference(name, ref(last.get(0)[0], last.get(0)[1], last.get(last.size() - 1)[0], f), color, dash);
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
