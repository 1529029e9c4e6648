package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A rule that writes while the plan is computed (a KBA's write/1 left in a policy)
 * goes to standard error; --json's standard output stays one JSON document
 * (issue 15, defect 6). One Policy-Base per JVM: a test class of its own.
 */
class PolicyRuleOutputTest {
    @Test
    void aWritingRuleDoesNotCorruptJson(@TempDir Path dir) throws Exception {
        Path kb = kbh.testing.PolicyBaseCopy.of("office", dir);
        Path senior = kb.resolve("senior.P");
        String text = Files.readString(senior);
        // Every seniority comparison the planner makes now also writes a line.
        String patched = text.replaceFirst("(?m)^rank\\(([^)]*)\\)\\s*:-", "rank($1) :- write(user_output, compared_by_policy), nl,");
        assertTrue(!patched.equals(text), "senior.P has no rank/2 rule to patch:\n" + text);
        Files.writeString(senior, patched);
        CliProcess r = CliProcess.run(dir, 60, "plan", "office", "--case", "3", "--json", "--kb", kb.toString());
        assertEquals(0, r.code(), r.out() + r.err());
        new ObjectMapper().readTree(r.out());
        assertTrue(!r.out().contains("compared_by_policy"), r.out());
        assertTrue(r.err().contains("compared_by_policy"), "the rule's output should be on standard error: " + r.err());
    }
}
