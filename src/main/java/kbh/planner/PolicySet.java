package kbh.planner;

/**
 * The three IDB sets of the thesis's Fig. 5.4-2, each as the goal the KB
 * Planner is asked. The thesis counted 13, 36 and 49 rules; we count ours
 * from the loaded clauses (src/main/prolog/bench/bench_rules.pl).
 */
public enum PolicySet {
    /** (a) the confidential delivery policy only. */
    CONFID("confid", "policy_confid_delivery:confid_delivery(A)", 13),
    /** (b) confidential plus urgent delivery by seniority. */
    CONFID_URGENT("confid_urgent",
            "policy_confid_delivery:confid_delivery(A), policy_urgent_delivery:urgent_delivery_list(L)", 36),
    /** (c) all three policies: the full plan, persons and rooms. */
    ALL("all", "plan_obj_delivery:delivery_list(P), plan_obj_delivery:delivery_location(L)", 49);

    private final String label;
    private final String goal;
    private final int thesisRules;

    PolicySet(String label, String goal, int thesisRules) {
        this.label = label;
        this.goal = goal;
        this.thesisRules = thesisRules;
    }

    /** @return the name used in planner.csv's set column */
    public String label() {
        return label;
    }

    /** @return the goal text, module-qualified */
    public String goal() {
        return goal;
    }

    /** @return the rule count the thesis gave for this set */
    public int thesisRules() {
        return thesisRules;
    }
}
