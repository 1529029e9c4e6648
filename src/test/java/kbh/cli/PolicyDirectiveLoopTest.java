package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A Policy-Base's own goal that never ends (:- repeat, fail.) is stopped under
 * --time-limit while the Policy-Base loads, and reported with its file and line
 * (issue 15, defect 6). One Policy-Base per JVM: a test class of its own.
 */
class PolicyDirectiveLoopTest {
    @Test
    @Timeout(60)
    void theLoopIsStoppedAtTheTimeLimit(@TempDir Path dir) throws Exception {
        Path kb = kbh.testing.PolicyBaseCopy.of("office", dir);
        Files.writeString(kb.resolve("zz_loop.P"), "p(1).\n:- repeat, fail.\n");
        long t0 = System.nanoTime();
        CliProcess r = CliProcess.run(dir, 60, "plan", "office", "--case", "3", "--json", "--time-limit", "300",
                "--kb", kb.toString());
        double seconds = (System.nanoTime() - t0) / 1e9;
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains("zz_loop.P:2: error: the directive ran past the time limit of 0.3 s"), r.err());
        assertTrue(r.out().isEmpty(), r.out());
        assertTrue(seconds < 30, "loading took " + seconds + " s");
    }
}
