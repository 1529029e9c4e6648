import java.nio.file.*; import java.time.Duration; import java.util.*;
import kbh.planner.*; import org.jpl7.*;
public class Stress { public static void main(String[] a) throws Exception {
  KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofMillis(20));
  KBPlanner.class.getName();
  int timeouts = 0, ok = 0, wrong = 0; long worstOver = 0;
  Random r = new Random(1);
  for (int i = 0; i < java.lang.Integer.parseInt(a[0]); i++) {
    int kind = r.nextInt(10);
    long t0 = System.nanoTime();
    try {
      if (kind == 0) { k.once("repeat, fail"); wrong++; }
      else if (kind == 1) { if (k.once("numlist(1, 20000, L), sum_list(L, S)") == null) wrong++; else ok++; }
      else { if (k.once("X = 1") == null) wrong++; else ok++; }
    } catch (PlannerTimeoutException e) {
      long over = (System.nanoTime() - t0) / 1000000 - 20;
      worstOver = Math.max(worstOver, over);
      if (kind == 0) timeouts++; else { wrong++; System.out.println("spurious timeout at " + i + " kind " + kind); }
    }
  }
  System.out.println("ok " + ok + " timeouts " + timeouts + " wrong " + wrong + " worst overrun ms " + worstOver);
  long t0 = System.nanoTime();
  try { k.once("sleep(1)"); System.out.println("sleep(1) not stopped: " + (System.nanoTime()-t0)/1000000 + " ms"); }
  catch (PlannerTimeoutException e) { System.out.println("sleep(1) stopped after " + (System.nanoTime()-t0)/1000000 + " ms"); }
  t0 = System.nanoTime();
  try { k.once("call_with_time_limit(0.02, sleep(1))"); System.out.println("library: sleep(1) not stopped: " + (System.nanoTime()-t0)/1000000 + " ms"); }
  catch (PlannerTimeoutException e) { System.out.println("library: sleep(1) stopped after " + (System.nanoTime()-t0)/1000000 + " ms"); }
  System.out.println("threads: " + k.once("findall(A-S, thread_property(A, status(S)), L)"));
}}
