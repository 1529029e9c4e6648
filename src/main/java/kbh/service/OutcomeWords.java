package kbh.service;

import java.util.Map;
import kbh.planner.PolicyException;

/**
 * The one vocabulary of what becomes of a task on arrival, for every setting: the words the Policy-Base's
 * execution-time policies answer (failure_action/3, handover_failure_action/3), each naming one of KBH's
 * mechanisms. A knowledge-base administrator adds a word of their own by naming an existing mechanism in the
 * folder's kbh_setting.P: {@code outcome_means(visit_later, retry_later).}
 */
public final class OutcomeWords {
    /** KBH's own words, the thesis's among them (retry_after_remaining, abort_and_return). */
    private static final Map<String, TaskResult.Outcome> BUILT_IN = Map.of(
            "done", TaskResult.Outcome.DONE,
            "carry_on", TaskResult.Outcome.DONE,
            "give_up", TaskResult.Outcome.FAILED,
            "retry_later", TaskResult.Outcome.RETRY_LATER,
            "retry_after_remaining", TaskResult.Outcome.RETRY_LATER,
            "abort_round", TaskResult.Outcome.ABORT_ROUND,
            "abort_and_return", TaskResult.Outcome.ABORT_ROUND);

    private final Map<String, String> extensions;
    private final boolean rounds;

    /**
     * @param extensions the folder's outcome_means/2: a KBA's word to one of KBH's
     * @param rounds true when the setting goes out on rounds: only there is a task tried later in the round, or
     *     a round called off
     */
    public OutcomeWords(Map<String, String> extensions, boolean rounds) {
        this.extensions = Map.copyOf(extensions);
        this.rounds = rounds;
    }

    /**
     * @param word what the policy answered
     * @param asked the predicate that answered, for the message, e.g. "failure_action/3"
     * @return the mechanism the word names
     * @throws PolicyException when the word names none, or one this setting does not have
     */
    public TaskResult.Outcome of(String word, String asked) {
        String named = extensions.getOrDefault(word, word);
        TaskResult.Outcome o = BUILT_IN.get(named);
        if (o == null) {
            throw new PolicyException(asked + " answered '" + word + "'" + (named.equals(word) ? ""
                    : " (outcome_means/2: " + named + ")") + ", which names none of KBH's outcomes ("
                    + String.join(", ", BUILT_IN.keySet().stream().sorted().toList()) + "); add outcome_means("
                    + word + ", ONE_OF_THEM) to kbh_setting.P");
        }
        if (!rounds && (o == TaskResult.Outcome.RETRY_LATER || o == TaskResult.Outcome.ABORT_ROUND)) {
            throw new PolicyException(asked + " answered '" + word + "', but this setting re-plans at every task"
                    + " boundary and goes out on no rounds: a task cannot be tried later in the round, nor a round"
                    + " called off (say done, carry_on or give_up)");
        }
        return o;
    }
}
