import java.nio.file.*; import java.time.Duration; import java.util.*;
import kbh.bench.OfficeKb; import kbh.planner.*; import kbh.planner.office.OfficePlanner;
public class MicroAB {
  static double med(long[] t) { long[] c = t.clone(); Arrays.sort(c); return c[c.length/2] / 1000.0; }
  static long[] time(int n, Runnable r) { long[] t = new long[n]; for (int i = 0; i < n; i++) { long t0 = System.nanoTime(); r.run(); t[i] = System.nanoTime() - t0; } return t; }
  public static void main(String[] a) throws Exception {
    int n = java.lang.Integer.parseInt(a[0]);
    KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofSeconds(2));
    OfficeKb data = OfficeKb.generate(17, 7, 3, 54);
    OfficePlanner office = new OfficePlanner(k);
    office.setPersons(data.persons()); office.setRooms(data.rooms()); office.setObjects(data.objects());
    String all = "plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L)";
    double[] s = new double[3];
    for (int round = 0; round < 3; round++) {
      s[0] = med(time(n, () -> k.once("true")));
      s[1] = med(time(n, () -> k.once("policy_confid_delivery:confid_delivery(A)")));
      s[2] = med(time(n, () -> k.once(all)));
    }
    System.out.printf("true %.2f confid %.2f all(17x7) %.2f us%n", s[0], s[1], s[2]);
    System.exit(0);
  }
}
