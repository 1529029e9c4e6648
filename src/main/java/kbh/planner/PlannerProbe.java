package kbh.planner;

import java.nio.file.Path;
import java.util.Map;
import kbh.util.KbhHome;
import org.jpl7.Atom;
import org.jpl7.Term;

/**
 * The KB Planner's side of the planner benchmark (Fig. 5.4-2): counts the
 * rules a policy set uses, and runs a set's goal, so that the benchmark
 * itself holds no Prolog.
 */
public final class PlannerProbe {
    private final KBPlanner kb;

    /** @param kb a KB Planner loaded with an office Policy-Base */
    public PlannerProbe(KBPlanner kb) {
        this.kb = kb;
        kb.once("use_module(?)", new Atom(KbhHome.get().resolve("src/main/prolog/bench/bench_rules.pl").toString()));
    }

    /** @return how many rules of the Policy-Base in dir the set's goal uses (bench_rules.pl) */
    public int ruleCount(Path dir, PolicySet set) {
        Map<String, Term> r = kb.once("bench_rules:bench_rule_count(?, (" + set.goal() + "), Rules, _)",
                new Atom(dir.toString()));
        return r.get("Rules").intValue();
    }

    /** Asks the cheapest goal there is, to measure the fixed cost of one KB Planner call. */
    public void askTrue() {
        kb.once("true");
    }

    /** @return true when the confidential delivery policy finds the EDB's request valid */
    public boolean requestValid() {
        Map<String, Term> valid = kb.once("policy_confid_delivery:confid_delivery(A)");
        return valid != null && "Valid".equals(Terms.text(valid.get("A")));
    }

    /** Collects Prolog's garbage, so that a measurement does not pay for the one before. */
    public void collectGarbage() {
        kb.once("garbage_collect");
    }

    /** @return true when the set's goal succeeds on the EDB */
    public boolean run(PolicySet set) {
        return kb.once(set.goal()) != null;
    }
}
