import java.nio.file.*; import java.time.Duration; import java.util.*; import java.util.concurrent.locks.LockSupport;
import kbh.planner.*; import org.jpl7.*;
public class Micro2 {
  static double med(long[] t) { long[] c = t.clone(); Arrays.sort(c); return c[c.length/2] / 1000.0; }
  static double timeGap(int n, long gapNs, Runnable r) { long[] t = new long[n]; for (int i = 0; i < n; i++) { if (gapNs > 0) LockSupport.parkNanos(gapNs); long t0 = System.nanoTime(); r.run(); t[i] = System.nanoTime() - t0; } return med(t); }
  public static void main(String[] a) throws Exception {
    int n = java.lang.Integer.parseInt(a[0]);
    KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofSeconds(2));
    PrologEngine e = PrologEngine.get();
    Term tTrue = Util.textToTerm("true");
    Term tLim = Util.textToTerm("call_with_time_limit(2.0, true)");
    Term tInf = Util.textToTerm("call_with_inference_limit(true, 100000000, _)");
    for (int round = 0; round < 3; round++) {
      System.out.println("round " + round + " load " + Files.readString(Path.of("/proc/loadavg")).split(" ")[0]);
      for (long gap : new long[] {0, 50_000, 1_000_000}) {
        System.out.printf("  gap %7d ns: on-thread true %.2f  cwtl %.2f  inflimit %.2f | hand-off true %.2f  cwtl %.2f  once(true) %.2f us%n", gap,
          e.call(() -> timeGap(n, gap, () -> new Query(tTrue).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tLim).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tInf).oneSolution())),
          timeGap(n, gap, () -> e.call(() -> new Query(tTrue).oneSolution())),
          timeGap(n, gap, () -> e.call(() -> new Query(tLim).oneSolution())),
          timeGap(n, gap, () -> k.once("true")));
      }
    }
    System.exit(0);
  }
}
