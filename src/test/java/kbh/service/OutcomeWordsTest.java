package kbh.service;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import kbh.planner.PolicyException;
import org.junit.jupiter.api.Test;

/** The one vocabulary of what becomes of a task on arrival, and a KBA's own words for it. */
class OutcomeWordsTest {
    @Test
    void theThesisWordsAndKbhsNameTheMechanisms() {
        OutcomeWords rounds = new OutcomeWords(Map.of(), true);
        assertEquals(TaskResult.Outcome.RETRY_LATER, rounds.of("retry_after_remaining", "failure_action/3"));
        assertEquals(TaskResult.Outcome.RETRY_LATER, rounds.of("retry_later", "failure_action/3"));
        assertEquals(TaskResult.Outcome.ABORT_ROUND, rounds.of("abort_and_return", "failure_action/3"));
        assertEquals(TaskResult.Outcome.FAILED, rounds.of("give_up", "failure_action/3"));
        assertEquals(TaskResult.Outcome.DONE, rounds.of("carry_on", "handover_failure_action/3"));
    }

    @Test
    void aKbaWordNamesAMechanism() {
        OutcomeWords w = new OutcomeWords(Map.of("visit_later", "retry_later", "leave_it", "carry_on"), true);
        assertEquals(TaskResult.Outcome.RETRY_LATER, w.of("visit_later", "failure_action/3"));
        assertEquals(TaskResult.Outcome.DONE, w.of("leave_it", "failure_action/3"));
    }

    @Test
    void aWordThatNamesNoMechanismOrOneTheSettingLacksIsRefusedInOneSentence() {
        OutcomeWords noRounds = new OutcomeWords(Map.of("nap", "sleep"), false);
        PolicyException unknown = assertThrows(PolicyException.class, () -> noRounds.of("nap", "failure_action/3"));
        assertTrue(unknown.getMessage().startsWith("failure_action/3 answered 'nap' (outcome_means/2: sleep), which"
                + " names none of KBH's outcomes (abort_and_return, abort_round, carry_on, done, give_up,"
                + " retry_after_remaining, retry_later)"), unknown.getMessage());
        PolicyException noRound = assertThrows(PolicyException.class,
                () -> noRounds.of("retry_later", "handover_failure_action/3"));
        assertTrue(noRound.getMessage().contains("goes out on no rounds"), noRound.getMessage());
    }
}
