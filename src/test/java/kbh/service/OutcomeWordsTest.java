package kbh.service;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import kbh.planner.PolicyException;
import org.junit.jupiter.api.Test;

/**
 * KBH's four mechanisms of what becomes of a task on arrival. The words that name them are the Policy-Base's
 * (lib/kbh_outcomes.pl and its .plt); Java carries out a mechanism only where the setting has it.
 */
class OutcomeWordsTest {
    @Test
    void eachMechanismIsCarriedOutWhereTheSettingHasIt() {
        OutcomeWords rounds = new OutcomeWords(true);
        assertEquals(TaskResult.Outcome.RETRY_LATER, rounds.of("retry_later", "retry_after_remaining", "failure_action/3"));
        assertEquals(TaskResult.Outcome.ABORT_ROUND, rounds.of("abort_round", "abort_and_return", "failure_action/3"));
        assertEquals(TaskResult.Outcome.FAILED, rounds.of("give_up", "give_up", "failure_action/3"));
        assertEquals(TaskResult.Outcome.DONE, rounds.of("done", "carry_on", "handover_failure_action/3"));
    }

    @Test
    void aMechanismTheSettingLacksOrNoneAtAllIsRefusedInOneSentence() {
        OutcomeWords noRounds = new OutcomeWords(false);
        PolicyException noRound = assertThrows(PolicyException.class,
                () -> noRounds.of("retry_later", "visit_later", "handover_failure_action/3"));
        assertTrue(noRound.getMessage().startsWith("handover_failure_action/3 answered 'visit_later', but this setting"
                + " re-plans at every task boundary and goes out on no rounds"), noRound.getMessage());
        PolicyException none = assertThrows(PolicyException.class, () -> noRounds.of("sleep", "nap", "failure_action/3"));
        assertTrue(none.getMessage().contains("none of KBH's mechanisms (abort_round, done, give_up, retry_later)"),
                none.getMessage());
    }
}
