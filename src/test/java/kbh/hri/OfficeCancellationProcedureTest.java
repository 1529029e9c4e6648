package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * What becomes of an object withdrawn on the way is the office's cancellation procedure, not Java's: a KBA who
 * has it taken back to the desk at once (steps, as the hospital's procedure gives) sees the robot drive there once
 * the leg under way ends, and nothing ride back with the round. (OfficeConsoleTest shows the bundled answer,
 * with_the_round.)
 */
class OfficeCancellationProcedureTest {
    @Test
    void aProcedureOfStepsTakesTheWithdrawnObjectBackAtOnce(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("office", dir);
        PolicyBaseCopy.edit(kb, "setting_contract.P", "cancellation(_, _, with_the_round).",
                "cancellation(request(Id, _, _, _, _, _, _), _, [step(secretaryDesk, P, O)]) :-\n"
                        + "    format(string(P), \"bring object ~w back to the desk\", [Id]),\n"
                        + "    format(string(O), \"object ~w is back at the desk\", [Id]).");
        ConsoleRun r = ConsoleRun.run("login secretary\nrequest Mail kim urgent\nrequest Notes park\nstart\nwait 10\n"
                + "cancel 2\nwait\n", "--world", "office", "--kb", kb.toString(), "--speed", "200");
        assertEquals(0, r.exitCode, r.output);
        int cancelled = r.indexOf("Request 2 cancelled by secretary", 0);
        // The leg under way (to kim's room) is driven to its end; then the procedure, before the round ends.
        int delivered = r.indexOf("Delivered object 1", cancelled);
        int toDesk = r.indexOf("Going to Secretary's Desk", delivered);
        int back = r.indexOf("At secretaryDesk: object 2 is back at the desk", toDesk);
        r.indexOf("Robot back at secretaryDesk; reporting: 1 delivered", back);
        assertTrue(!r.output.contains("goes back to secretaryDesk with the robot"), r.output);
        assertTrue(!r.output.contains("withdrawn and brought back"), r.output);
    }
}
