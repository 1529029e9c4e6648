package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A rule that calls a predicate no module defines is named with its own file and line when a
 * plan reaches it (issue 15, defect 6: it was reported against the module KBH called, without
 * a line). One Policy-Base per JVM: a test class of its own.
 */
class MissingPredicateTest {
    private static final String RANK_4 = "rank(SId, 4) :-";

    /** Makes senior.P's rank(SId, 4) rule call a predicate that no module defines. */
    static void breakRank(Path kb) throws IOException {
        Path senior = kb.resolve("senior.P");
        String text = Files.readString(senior);
        assertTrue(text.contains(RANK_4), text);
        Files.writeString(senior, text.replace(RANK_4, RANK_4 + " not_in_any_module(SId),"));
    }

    /** @return the line of senior.P where the rank(SId, 4) rule starts */
    static int rankLine(Path kb) throws IOException {
        List<String> lines = Files.readAllLines(kb.resolve("senior.P"));
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).startsWith(RANK_4)) {
                return i + 1;
            }
        }
        throw new AssertionError("no rank(SId, 4) rule in senior.P");
    }

    @Test
    void thePlanNamesTheCallingClause(@TempDir Path dir) throws Exception {
        Path kb = kbh.testing.PolicyBaseCopy.of("office", dir);
        breakRank(kb);
        CliRunner r = CliRunner.run("plan", "office", "--case", "3", "--kb", kb.toString());
        assertEquals(1, r.code(), r.out() + r.err());
        assertTrue(r.err().contains(kb.resolve("senior.P") + ":" + rankLine(kb)
                + ": error: rank/2 calls senior:not_in_any_module/1, which no module of the Policy-Base defines"),
                r.err());
    }
}
