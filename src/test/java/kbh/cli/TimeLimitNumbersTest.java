package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Every --time-limit a person gives is checked, once, by the KB Planner's one rule: from 1 ms to an hour. */
class TimeLimitNumbersTest {
    @Test
    void aTimeLimitOutsideOneMillisecondToAnHourIsOneSentenceOnEveryCommand() {
        for (String[] args : new String[][] {{"check", "--kb", "src/main/prolog/office", "--time-limit", "-5"},
            {"diff", "--kb", "src/main/prolog/office", "--kb", "src/main/prolog/office-scalable", "--time-limit", "0"},
            {"plan", "hospital", "--time-limit", "99999999999"}}) {
            CliRunner r = CliRunner.run(args);
            assertEquals(2, r.code(), String.join(" ", args) + ": " + r.out() + r.err());
            assertTrue(r.err().contains("must be from 1 to 3600000 ms (an hour), not "), r.err());
            assertTrue(!r.err().contains("Exception"), r.err());
        }
    }
}
