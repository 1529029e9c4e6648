import java.nio.file.*; import java.time.Duration; import java.util.*;
import kbh.bench.OfficeKb; import kbh.planner.KBPlanner; import org.jpl7.Term;
public class JplProbe { public static void main(String[] a) throws Exception {
  int persons = Integer.parseInt(a[0]), objects = Integer.parseInt(a[1]), n = Integer.parseInt(a[2]);
  String what = a.length > 3 ? a[3] : "all";
  OfficeKb kb = OfficeKb.generate(persons, objects, 3, 54);
  Path f = Path.of("/tmp/jplw/kb-" + persons + "-" + objects + ".P"); Files.writeString(f, kb.toPrologFacts());
  KBPlanner k = new KBPlanner(Path.of(System.getProperty("probe.kb", "/work/wt-jpl/src/main/prolog/office")), Duration.ofMinutes(5));
  k.once("use_module('/tmp/jplw/probe')");
  String pre = System.getProperty("probe.pre"); if (pre != null) System.out.println("pre " + pre + " -> " + k.once(pre));
  if (what.equals("flags")) { k.once("probe:dump_flags('/tmp/jplw/flags-jpl.txt')"); System.exit(0); }
  k.once("probe:probe_load('" + f + "')");
  Thread.sleep(Long.getLong("probe.sleep", 0L));
  String goal = "plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L)";
  Map<String, Term> r = k.once("probe:probe_time((" + goal + "), " + n + ", M, C, I)");
  System.out.printf("jpl wall %.3f cpu %.3f inf %s%n", r.get("M").doubleValue(), r.get("C").doubleValue(), r.get("I"));
  if (System.getProperty("probe.javaside") == null) System.exit(0);
  long[] ts = new long[n];
  for (int i = 0; i < n; i++) { long t0 = System.nanoTime(); k.once(goal); ts[i] = System.nanoTime() - t0; }
  Arrays.sort(ts); System.out.printf("jpl java-side once() median %.3f ms%n", ts[n/2] / 1e6);
  for (int i = 0; i < n; i++) { long t0 = System.nanoTime(); k.once("\\+ \\+ (" + goal + ")"); ts[i] = System.nanoTime() - t0; }
  Arrays.sort(ts); System.out.printf("jpl java-side once(\\+\\+) median %.3f ms%n", ts[n/2] / 1e6);
  System.exit(0);
}}
