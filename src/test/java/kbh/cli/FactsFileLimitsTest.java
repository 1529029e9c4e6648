package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A facts file cannot kill the JVM: a fact nested thousands deep (which
 * overflowed the Prolog thread's C stack through JPL, exit 139) or a list of
 * hundreds of thousands of elements is refused with its file and line.
 */
class FactsFileLimitsTest {
    private static CliRunner plan(Path file) {
        return CliRunner.run("plan", "office", "--objects", file.toString());
    }

    @Test
    void deepFactsAreRefusedWithTheirLine(@TempDir Path dir) throws Exception {
        for (int depth : new int[] {1_800, 60_000, 120_000}) {
            Path f = dir.resolve("deep" + depth + ".P");
            Files.writeString(f, "% objects\nobject(1, 'Mail', " + "f(".repeat(depth) + "kim" + ")".repeat(depth)
                    + ", 1, 0).\n");
            CliRunner r = plan(f);
            assertEquals(2, r.code(), r.err());
            // Past 10,000 brackets the file is refused before SWI-Prolog's reader, which 120,000 overflowed.
            assertTrue(r.err().contains(f + (depth < 10_000 ? ":2: a term nested more than 64 levels deep"
                    : ":2: brackets nested more than 10,000 deep")), r.err());
        }
    }

    @Test
    void longListsAndHugeClausesAreRefused(@TempDir Path dir) throws Exception {
        Path list = dir.resolve("list.P");
        Files.writeString(list, "object(1, 'Mail', [" + "kim,".repeat(19_999) + "kim], 1, 0).\n");
        CliRunner r = plan(list);
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("a list of 20,000 elements: at most 10,000"), r.err());
        Path huge = dir.resolve("huge.P");
        Files.writeString(huge, "object(1, 'Mail', [" + "kim,".repeat(199_999) + "kim], 1, 0).\n");
        r = plan(huge);
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("huge.P:1: a clause of"), r.err());
    }

    @Test
    void anOrdinaryFactsFileStillPlans(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("objects.P");
        Files.writeString(f, "object(1, 'Mail', kim, 0, 1).\nobject(2, 'Fax', lee, 0, 0).\n");
        CliRunner r = plan(f);
        assertEquals(0, r.code(), r.err() + r.out());
        assertTrue(r.out().contains("kim"), r.out());
    }
}
