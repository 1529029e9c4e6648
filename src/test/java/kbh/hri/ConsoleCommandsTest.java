package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The HRI Panel's command language: aliases, quotes, and one-sentence errors. */
class ConsoleCommandsTest {
    @Test
    void aliasesMapToTheCommandAndQuotesKeepALabelTogether() {
        ConsoleCommands.Line l = ConsoleCommands.parse("R guide p03 \"Doctors Room\" 'VIP Cabin'").line();
        assertEquals("request", l.command());
        assertEquals(List.of("guide", "p03", "Doctors Room", "VIP Cabin"), l.args());
        assertEquals("quit", ConsoleCommands.parse("exit").line().command());
        assertEquals("status", ConsoleCommands.parse("  st ").line().command());
    }

    @Test
    void blankLinesAreNothingAndBadLinesSayWhy() {
        ConsoleCommands.Parsed blank = ConsoleCommands.parse("   ");
        assertNull(blank.line());
        assertNull(blank.error());
        assertTrue(ConsoleCommands.parse("reschedul").error().contains("did you mean reschedule?"));
        assertTrue(ConsoleCommands.parse("xyzzy").error().startsWith("unknown command 'xyzzy'"));
        assertTrue(ConsoleCommands.parse("request guide \"Female").error().contains("quote is not closed"));
        assertEquals("a quote is not closed: write a name with spaces as \"Female Ward\"",
                ConsoleCommands.parse("login 'n01").error());
    }
}
