package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A Policy-Base's own goal (:- write(hello_from_policy).) cannot end KBH, reach --json's standard
 * output, or fail without its file and line (issue 15, defect 6). One
 * Policy-Base per JVM: each such goal has a test class of its own.
 */
class PolicyDirectivePrintTest {
    @Test
    void theDirectiveIsGuarded(@TempDir Path dir) throws Exception {
        Path kb = kbh.testing.PolicyBaseCopy.of("office", dir);
        Files.writeString(kb.resolve("zz_bad.P"), ":- write(hello_from_policy).\n");
        CliProcess r = CliProcess.run(dir, 60, "plan", "office", "--case", "3", "--json", "--kb", kb.toString());
        assertEquals(0, r.code(), r.out() + r.err());
        assertTrue(r.out().isEmpty() || r.out().startsWith("{"), "the policy's output reached --json: " + r.out());
        assertTrue(!r.out().contains("hello_from_policy"), r.out());
        assertTrue(r.err().contains("zz_bad.P:1: warning: the directive printed \"hello_from_policy\""), r.err());
    }
}
