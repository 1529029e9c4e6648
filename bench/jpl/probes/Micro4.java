import java.nio.file.*; import java.time.Duration; import java.util.*; import java.util.concurrent.locks.LockSupport;
import kbh.planner.*; import org.jpl7.*;
public class Micro4 {
  static double med(long[] t) { long[] c = t.clone(); Arrays.sort(c); return c[c.length/2] / 1000.0; }
  static double timeGap(int n, long gapNs, Runnable r) { long[] t = new long[n]; for (int i = 0; i < n; i++) { if (gapNs > 0) LockSupport.parkNanos(gapNs); long t0 = System.nanoTime(); r.run(); t[i] = System.nanoTime() - t0; } return med(t); }
  public static void main(String[] a) throws Exception {
    int n = java.lang.Integer.parseInt(a[0]);
    KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofSeconds(2));
    PrologEngine e = PrologEngine.get();
    k.once("alarm(100000, throw(time_limit_exceeded), Id, [install(false), remove(false)]), nb_setval(kbh_alarm, Id)");
    k.once("assertz(user:(kbh_lim(T, G) :- nb_getval(kbh_alarm, Id), setup_call_cleanup(install_alarm(Id, T), G, uninstall_alarm(Id))))");
    k.once("assertz(user:(kbh_flag(T, G) :- get_time(N), D is N + T, setup_call_cleanup(flag(kbh_deadline, _, D), G, flag(kbh_deadline, _, 0))))");
    Term tTrue = Util.textToTerm("true");
    Term tLim = Util.textToTerm("call_with_time_limit(2.0, true)");
    Term tPers = Util.textToTerm("kbh_lim(2.0, true)");
    Term tFlag = Util.textToTerm("kbh_flag(2.0, true)");
    System.out.println("persistent alarm stops a loop: " + k.once("catch(kbh_lim(0.2, (repeat, fail)), E, true)") + "; again: " + k.once("catch(kbh_lim(0.2, (repeat, fail)), E, true)") + "; after, true: " + k.once("kbh_lim(0.2, true)"));
    for (int round = 0; round < 3; round++) {
      System.out.println("round " + round + " load " + Files.readString(Path.of("/proc/loadavg")).split(" ")[0]);
      for (long gap : new long[] {0, 50_000}) {
        System.out.printf("  gap %6d ns on-thread: true %.2f cwtl %.2f persistent-alarm %.2f flag-deadline %.2f | hand-off: true %.2f cwtl %.2f persistent %.2f flag %.2f us%n", gap,
          e.call(() -> timeGap(n, gap, () -> new Query(tTrue).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tLim).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tPers).oneSolution())),
          e.call(() -> timeGap(n, gap, () -> new Query(tFlag).oneSolution())),
          timeGap(n, gap, () -> e.call(() -> new Query(tTrue).oneSolution())),
          timeGap(n, gap, () -> e.call(() -> new Query(tLim).oneSolution())),
          timeGap(n, gap, () -> e.call(() -> new Query(tPers).oneSolution())),
          timeGap(n, gap, () -> e.call(() -> new Query(tFlag).oneSolution())));
      }
    }
    System.exit(0);
  }
}
