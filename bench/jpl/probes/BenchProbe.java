import java.io.PrintWriter; import java.nio.file.Path; import java.util.*;
import kbh.bench.*;
public class BenchProbe { public static void main(String[] a) throws Exception {
  List<Integer> ps = new ArrayList<>(), os = new ArrayList<>();
  for (String s : a[0].split(",")) ps.add(Integer.parseInt(s));
  for (String s : a[1].split(",")) os.add(Integer.parseInt(s));
  Sampler s = a.length > 2 && a[2].equals("quick") ? Sampler.quick() : Sampler.full();
  PlannerBenchmark b = new PlannerBenchmark(new PlannerBenchmark.Grid(ps, os, List.of(), 3), 54, s, "swipl",
      new PrintWriter(System.err), Path.of("/work/wt-jpl/src/main/prolog/office"));
  List<BenchResult> rs = b.run();
  System.out.printf("true-overhead %.4f ms%n", b.jplOverheadMs());
  for (BenchResult r : rs) System.out.printf("  row %s %dx%d %.3f (%d reps)%n", r.backend(), r.persons(), r.objects(), r.medianMs(), r.reps());
  Map<String, Double> jpl = new HashMap<>();
  for (BenchResult r : rs) if (r.backend().equals("jpl")) jpl.put(r.persons() + "x" + r.objects(), r.medianMs());
  for (BenchResult r : rs) if (r.backend().equals("swipl")) { double j = jpl.get(r.persons() + "x" + r.objects());
     System.out.printf("%dx%d jpl %.3f swipl %.3f ratio %.2f%n", r.persons(), r.objects(), j, r.medianMs(), j / r.medianMs()); }
  System.exit(0);
}}
