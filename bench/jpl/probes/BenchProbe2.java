import java.nio.file.*; import java.time.Duration; import java.util.*;
import kbh.bench.*; import kbh.planner.*; import kbh.planner.office.OfficePlanner; import org.jpl7.Term;
public class BenchProbe2 { public static void main(String[] a) throws Exception {
  int persons = Integer.parseInt(a[0]), objects = Integer.parseInt(a[1]), n = Integer.parseInt(a[2]);
  String load = a.length > 3 ? a[3] : "java";
  OfficeKb data = OfficeKb.generate(persons, objects, 3, 54);
  KBPlanner k = new KBPlanner(Path.of("/work/wt-jpl/src/main/prolog/office"), Duration.ofMinutes(30));
  k.once("use_module('/tmp/jplw/probe')");
  String pre = System.getProperty("probe.pre"); if (pre != null) System.out.println("pre " + pre + " -> " + k.once(pre));
  if (load.equals("java")) {
    OfficePlanner office = new OfficePlanner(k);
    office.setPersons(data.persons()); office.setRooms(data.rooms()); office.setObjects(data.objects());
    k.once("garbage_collect");
  } else {
    Path f = Path.of("/tmp/jplw/kb-" + persons + "-" + objects + ".P"); Files.writeString(f, data.toPrologFacts());
    k.once("probe:probe_load('" + f + "')");
  }
  String goal = "plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L)";
  for (int round = 0; round < 2; round++) {
  Map<String, Term> r = k.once("probe:probe_time((" + goal + "), " + n + ", M, C, I)");
  System.out.printf("jpl(%s) prolog-side wall %.3f cpu %.3f inf %s%n", load, r.get("M").doubleValue(), r.get("C").doubleValue(), r.get("I"));
  long[] ts = new long[n];
  for (int i = 0; i < n; i++) { long t0 = System.nanoTime(); k.once(goal); ts[i] = System.nanoTime() - t0; }
  Arrays.sort(ts); System.out.printf("jpl(%s) java-side once() median %.3f ms%n", load, ts[n/2] / 1e6);
  }
  System.exit(0);
}}
