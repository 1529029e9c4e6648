import java.nio.file.*; import java.time.Duration; import java.util.*; import java.util.concurrent.locks.LockSupport;
import kbh.planner.*; import org.jpl7.*;
public class Micro3 {
  static double med(long[] t) { long[] c = t.clone(); Arrays.sort(c); return c[c.length/2] / 1000.0; }
  static double timeGap(int n, long gapNs, Runnable r) { long[] t = new long[n]; for (int i = 0; i < n; i++) { if (gapNs > 0) LockSupport.parkNanos(gapNs); long t0 = System.nanoTime(); r.run(); t[i] = System.nanoTime() - t0; } return med(t); }
  public static void main(String[] a) throws Exception {
    int n = java.lang.Integer.parseInt(a[0]);
    KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofSeconds(2));
    PrologEngine e = PrologEngine.get();
    Term tLim = Util.textToTerm("call_with_time_limit(2.0, true)");
    Term tAl = Util.textToTerm("(alarm(2.0, throw(x), Id, [install(true)]), remove_alarm(Id))");
    Term tAlNoInst = Util.textToTerm("(alarm(2.0, throw(x), Id, [install(false)]), remove_alarm(Id))");
    for (int round = 0; round < 4; round++) {
      if (round == 2) System.out.println("guard: " + k.once("alarm(100000, true, G, [remove(false)])"));
      System.out.println("round " + round + " load " + Files.readString(Path.of("/proc/loadavg")).split(" ")[0]);
      for (long gap : new long[] {0, 50_000}) {
        System.out.printf("  gap %7d ns: on-thread cwtl %.2f  alarm+remove %.2f  alarm(noinstall)+remove %.2f us%n", gap,
          e.call(() -> timeGap(n, gap, () -> new Query(tLim).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tAl).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tAlNoInst).oneSolution())));
      }
    }
    System.exit(0);
  }
}
