package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A hospital Policy-Base without its start location is told so with the file that should hold it
 * (issue 15, defects 6 and 10: it was "access_policy.P:0", or "robot_start_location (null)").
 * One Policy-Base per JVM: the scenario runs in this class only, the other check through kbh doctor.
 */
class NoStartLocationTest {
    private static final String FACT = "(?m)^robot_start_location\\(.*\\)\\.\\s*$";

    private static Path copyWith(Path dir, String replacement) throws Exception {
        Path kb = kbh.testing.PolicyBaseCopy.of("hospital", dir);
        Path policy = kb.resolve("service_execution_policy.P");
        String text = Files.readString(policy);
        String changed = text.replaceAll(FACT, replacement);
        assertTrue(!changed.equals(text), "no robot_start_location fact to replace");
        Files.writeString(policy, changed);
        return kb;
    }

    @Test
    void anExportedPredicateWithoutClausesIsNamedInItsOwnFile(@TempDir Path dir) throws Exception {
        Path kb = copyWith(dir, "");
        CliRunner r = CliRunner.run("doctor", "--kb", kb.toString());
        assertEquals(3, r.code(), r.out());
        String line = kb.resolve("service_execution_policy.P") + ":";
        assertTrue(r.out().matches("(?s).*" + java.util.regex.Pattern.quote(line) + "\\d+: error: Exported procedure"
                + " service_execution_policy:robot_start_location/1 is not defined.*"), r.out());
        assertTrue(!r.out().contains(":0:"), r.out());
    }

    @Test
    void aStartLocationWithNoFactIsNamedNotNull(@TempDir Path dir) throws Exception {
        Path kb = copyWith(dir, ":- dynamic robot_start_location/1.");
        CliRunner r = CliRunner.run("scenario", "hospital", "--kb", kb.toString());
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains("the Policy-Base names no start location: service_execution_policy.P needs a fact"
                + " robot_start_location(Place)"), r.err());
        assertTrue(!r.err().contains("null"), r.err());
    }
}
