package kbh.service;

import java.util.Map;
import kbh.planner.PolicyException;

/**
 * KBH's four mechanisms of what becomes of a task on arrival. The vocabulary that names them (done, carry_on,
 * give_up, retry_after_remaining, abort_and_return, ... and a KBA's own outcome_means/2 words) is the Policy-Base's:
 * src/main/prolog/lib/kbh_outcomes.pl turns a policy's word into one of these; Java only carries it out, where the
 * setting has the mechanism.
 */
public final class OutcomeWords {
    private static final Map<String, TaskResult.Outcome> MECHANISMS = Map.of(
            "done", TaskResult.Outcome.DONE,
            "give_up", TaskResult.Outcome.FAILED,
            "retry_later", TaskResult.Outcome.RETRY_LATER,
            "abort_round", TaskResult.Outcome.ABORT_ROUND);

    private final boolean rounds;

    /**
     * @param rounds true when the setting goes out on rounds: only there is a task tried later in the round, or
     *     a round called off
     */
    public OutcomeWords(boolean rounds) {
        this.rounds = rounds;
    }

    /**
     * @param mechanism what kbh_outcomes.pl made of the policy's word
     * @param said the policy's word, for the message
     * @param asked the predicate that answered, for the message, e.g. "failure_action/3"
     * @return the mechanism
     * @throws PolicyException when it is none of KBH's, or one this setting does not have
     */
    public TaskResult.Outcome of(String mechanism, String said, String asked) {
        TaskResult.Outcome o = MECHANISMS.get(mechanism);
        if (o == null) {
            throw new PolicyException(asked + " answered '" + said + "', which the setting contract made '"
                    + mechanism + "', none of KBH's mechanisms (" + String.join(", ",
                    MECHANISMS.keySet().stream().sorted().toList()) + ")");
        }
        if (!rounds && (o == TaskResult.Outcome.RETRY_LATER || o == TaskResult.Outcome.ABORT_ROUND)) {
            throw new PolicyException(asked + " answered '" + said + "', but this setting re-plans at every task"
                    + " boundary and goes out on no rounds: a task cannot be tried later in the round, nor a round"
                    + " called off (say done, carry_on or give_up)");
        }
        return o;
    }
}
