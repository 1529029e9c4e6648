package kbh.cli;

import static kbh.cli.CheckCommandTest.lineOf;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A rule that never ends on the bundled facts is named, with its file and line, when kbh check stops the goal that
 * reached it; not "ran past its time limit" at request time. The short --time-limit only makes the test quicker:
 * what is asserted is the predicate named, not a duration.
 */
class CheckCommandLoopTest {
    @Test
    void aRuleThatCallsItselfIsNamedAtItsClause(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "user_priority_policy.P", "% Compare & Find",
                "user_rank(UID, R):- user(UID,_,nurse,_,_), user_rank(UID, R).\n% Compare & Find");
        Path file = kb.resolve("user_priority_policy.P");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString(), "--time-limit", "500");
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out() + r.err());
        assertTrue(r.out().contains(file + ":" + lineOf(file, "user_rank(UID, R):-") + ": error: user_rank/2 did not"
                + " finish within 0.5 s when asked "), r.out());
        assertTrue(r.out().contains(kb + ": 1 error, 0 warnings"), "named once, whichever goal reached it: " + r.out());
    }

    @Test
    void aRuleThatFollowsACycleOfFactsIsNamed(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        // A KBA's own ancestors rule in place of service_chain/2's guarded walk, and an is-a cycle for it to follow.
        PolicyBaseCopy.edit(kb, "task_procedure_base.P", "    isa_chain(is_a, S, Chain).",
                "    ancestors(S, Chain), !.\nancestors(S, [S|As]) :- is_a(S, P), ancestors(P, As).\nancestors(S, [S]).");
        PolicyBaseCopy.edit(kb, "task_procedure_base.P", "is_a(deliverMedicine, deliverObject).\n",
                "is_a(deliverMedicine, deliverObject).\nis_a(deliverObject, deliverMedicine).\n");
        Path file = kb.resolve("task_procedure_base.P");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString(), "--time-limit", "500");
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out() + r.err());
        assertTrue(r.out().contains(file + ":" + lineOf(file, "ancestors(S, [S|As]) :-") + ": error: ancestors/2 did"
                + " not finish within 0.5 s when asked "), r.out());
        assertTrue(r.out().contains(": error: is_a cycle: deliverMedicine -> deliverObject -> deliverMedicine"), r.out());
    }
}
