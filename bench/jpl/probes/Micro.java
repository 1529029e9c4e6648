import java.nio.file.*; import java.time.Duration; import java.util.*; import java.util.function.*;
import kbh.bench.OfficeKb; import kbh.planner.*; import kbh.planner.office.OfficePlanner; import org.jpl7.*;
public class Micro {
  static double med(long[] t) { long[] c = t.clone(); Arrays.sort(c); return c[c.length/2] / 1000.0; }
  static long[] time(int n, Runnable r) { long[] t = new long[n]; for (int i = 0; i < n; i++) { long t0 = System.nanoTime(); r.run(); t[i] = System.nanoTime() - t0; } return t; }
  public static void main(String[] a) throws Exception {
    int n = java.lang.Integer.parseInt(a[0]);
    KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofSeconds(2));
    OfficeKb data = OfficeKb.generate(17, 7, 3, 54);
    OfficePlanner office = new OfficePlanner(k);
    office.setPersons(data.persons()); office.setRooms(data.rooms()); office.setObjects(data.objects());
    PrologEngine e = PrologEngine.get();
    Term tTrue = Util.textToTerm("true");
    Term tLim = Util.textToTerm("call_with_time_limit(2.0, true)");
    Term tConfid = Util.textToTerm("policy_confid_delivery:confid_delivery(A)");
    Term tConfidLim = Util.textToTerm("call_with_time_limit(2.0, policy_confid_delivery:confid_delivery(A))");
    Term tConfidNN = Util.textToTerm("\\+ \\+ policy_confid_delivery:confid_delivery(A)");
    String all = "plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L)";
    Term tAll = Util.textToTerm(all);
    Term tAllNN = Util.textToTerm("\\+ \\+ (" + all + ")");
    for (int round = 0; round < 3; round++) {
      Map<String, Double> m = new LinkedHashMap<>();
      m.put("once(true) [product path]", med(time(n, () -> k.once("true"))));
      m.put("hand-off only (engine.call no Prolog)", med(time(n, () -> e.call(() -> null))));
      m.put("hand-off + Query(true).hasSolution", med(time(n, () -> e.call(() -> new Query(tTrue).hasSolution()))));
      m.put("hand-off + Query(cwtl(true)).oneSolution", med(time(n, () -> e.call(() -> new Query(tLim).oneSolution()))));
      // on the Prolog thread, no hand-off: per call
      m.put("on thread: Query(true).oneSolution", e.call(() -> med(time(n, () -> new Query(tTrue).oneSolution()))));
      m.put("on thread: Query(cwtl(true)).oneSolution", e.call(() -> med(time(n, () -> new Query(tLim).oneSolution()))));
      m.put("on thread: confid oneSolution", e.call(() -> med(time(n, () -> new Query(tConfid).oneSolution()))));
      m.put("on thread: \\+\\+confid hasSolution", e.call(() -> med(time(n, () -> new Query(tConfidNN).hasSolution()))));
      m.put("on thread: cwtl(confid) oneSolution", e.call(() -> med(time(n, () -> new Query(tConfidLim).oneSolution()))));
      m.put("once(confid) [product path]", med(time(n, () -> k.once("policy_confid_delivery:confid_delivery(A)"))));
      m.put("on thread: all oneSolution", e.call(() -> med(time(n, () -> new Query(tAll).oneSolution()))));
      m.put("on thread: \\+\\+all hasSolution", e.call(() -> med(time(n, () -> new Query(tAllNN).hasSolution()))));
      m.put("once(all) [product path]", med(time(n, () -> k.once(all))));
      Map<String, Term> r = k.once("use_module('/tmp/jplw/micro'), micro:m(" + n + ", A, B, C, D, E)");
      m.put("in Prolog: true", r.get("A").doubleValue());
      m.put("in Prolog: cwtl(2,true)", r.get("B").doubleValue());
      m.put("in Prolog: confid", r.get("C").doubleValue());
      m.put("in Prolog: cwtl(confid)", r.get("D").doubleValue());
      m.put("in Prolog: all", r.get("E").doubleValue());
      System.out.println("round " + round + " load " + Files.readString(Path.of("/proc/loadavg")).split(" ")[0]);
      m.forEach((key, v) -> System.out.printf("  %-45s %8.2f us%n", key, v));
    }
    System.exit(0);
  }
}
