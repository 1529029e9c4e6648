package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.jpl7.Term;

/**
 * The Policy-Base's hand-over and cancellation knowledge (module
 * {@code handover_policy}, a port addition): how long the robot waits at a
 * hand-over for a confirmation, what follows when none comes, and what the
 * robot does with what it carries when a service is broken off. A Policy-Base
 * without the module (an older copy) has none of it: hand-overs need no
 * confirmation and a cancel leaves things where they stand, as before; the
 * office's module gives only the waits (its failure action is the thesis's
 * failure_action/3).
 */
public final class HandOverPolicy {
    /**
     * One step of a cancellation procedure: go to a place, then say what became of the person or the goods.
     *
     * @param place a location name
     * @param purpose said when the robot sets off, e.g. "take p03 to nursesRoom, where a nurse looks after them"
     * @param outcome said on arrival, e.g. "p03 is left in the care of the nurses in nursesRoom"
     */
    public record Step(String place, String purpose, String outcome) {
    }

    private static final String MODULE = "handover_policy";
    private final KBPlanner kb;
    private final boolean present;
    private final boolean hasFailureAction;
    private final boolean hasProcedure;

    /** @param kb a loaded Policy-Base, with or without a handover_policy module */
    public HandOverPolicy(KBPlanner kb) {
        this.kb = kb;
        this.present = kb.holds("current_predicate(" + MODULE + ":handover_wait/3)");
        this.hasFailureAction = kb.holds("current_predicate(" + MODULE + ":handover_failure_action/3)");
        this.hasProcedure = kb.holds("current_predicate(" + MODULE + ":cancellation_procedure/7)");
    }

    /** @return true when the Policy-Base has the module */
    public boolean present() {
        return present;
    }

    /**
     * @param service the service's name in the Task-Procedure Base
     * @param kind the task's kind (take, hand, meet, ...)
     * @return the simulated seconds the robot waits for a confirmation, or -1 when the task is no hand-over
     */
    public double waitSeconds(String service, String kind) {
        if (!present || kind == null) {
            return -1;
        }
        Map<String, Term> r = kb.once(MODULE + ":handover_wait(?, ?, S)", Terms.atom(service), Terms.atom(kind));
        if (r == null) {
            return -1;
        }
        Term s = r.get("S");
        if (!(s.isInteger() || s.isFloat()) || !(s.doubleValue() > 0)) {
            throw new PolicyException("handover_wait/3 gave " + s + " seconds for the " + kind + " task of " + service
                    + "; it must be a number above 0");
        }
        return s.doubleValue();
    }

    /**
     * @param kind the task's kind (take, hand, meet, ...), or null when the Task-Procedure Base gives none
     * @return true when something changes hands at a task of this kind: the hand-over policy names it
     *     (handover_wait/3); a folder without the module (an older copy) has the thesis's one, the hand
     */
    public boolean namesHandOver(String service, String kind) {
        if (kind == null) {
            return false;
        }
        if (!present) {
            return kind.equals("hand");
        }
        return waitSeconds(service, kind) > 0;
    }

    /**
     * @return what follows when nobody confirmed the hand-over in time: a word of the one outcome vocabulary
     *     (give_up, carry_on, ... : kbh/service/OutcomeWords), give_up when the Policy-Base says nothing
     */
    public String failureAction(String service, String kind) {
        Map<String, Term> r = !hasFailureAction || kind == null ? null
                : kb.once(MODULE + ":handover_failure_action(?, ?, A)", Terms.atom(service), Terms.atom(kind));
        return r == null ? "give_up" : Terms.text(r.get("A"));
    }

    /**
     * @param done the kinds of the tasks already carried out, in order
     * @return the cancellation procedure of a request broken off after those tasks; empty when the robot carries
     *     nothing for it, or the Policy-Base has no procedure
     */
    public List<Step> cancellationProcedure(String service, String by, String forWhom, String from, String to,
            List<String> done) {
        if (!hasProcedure) {
            return List.of();
        }
        Term kinds = org.jpl7.Util.termArrayToList(done.stream().map(Terms::atom).toArray(Term[]::new));
        Map<String, Term> r = kb.once(MODULE + ":cancellation_procedure(?, ?, ?, ?, ?, ?, Steps)",
                Terms.atom(service), Terms.atom(by), Terms.atom(forWhom), Terms.atom(from), Terms.atom(to), kinds);
        if (r == null) {
            return List.of();
        }
        List<Step> out = new ArrayList<>();
        for (Term t : Terms.list(r.get("Steps"))) {
            if (!t.hasFunctor("step", 3)) {
                throw new PolicyException("cancellation_procedure/7 gave " + t + "; each step must be"
                        + " step(Place, Purpose, Outcome)");
            }
            out.add(new Step(Terms.text(t.arg(1)), Terms.text(t.arg(2)), Terms.text(t.arg(3))));
        }
        return out;
    }
}
