package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The console in a real pseudo-terminal (tmux, 140x45), typed at high speed while the robot runs at ten
 * times real time: every reply reaches the screen, robot events and the status row never overwrite
 * the line being typed, the cursor is back at the prompt, text typed during a wait is kept, and
 * leaving with a request not served (Ctrl-D) asks first.
 */
class TerminalConsoleTest {
    @TempDir
    Path dir;

    @Test
    void repliesEventsAndTheTypedLineStayIntactOnARealTerminal() throws Exception {
        try (TmuxTerminal t = TmuxTerminal.start(dir, 140, 45, kbh("console", "--world", "hospital", "--speed", "10"))) {
            t.awaitText("Type help for the commands", 60);
            // Typed without waiting for any answer, as fast as tmux sends keys.
            for (String line : List.of("login Mim", "request medicine p02 nursesRoom femaleWard", "schedule", "start",
                    "status", "why", "wait")) {
                t.typeLine(line);
            }
            t.awaitText("Target location #1 is Nurses Room", 60);
            t.type("people"); // typed ahead while the wait runs: it must stay on the input line
            String done = t.awaitText("the robot is idle at its start point", 120);
            for (String reply : List.of("logged in as n01 (nurse A. Mim", "request 1 accepted: deliverMedicine",
                    "Service plan generated: request 1", "state IN_SERVICE", "has the highest priority",
                    "At femaleWard: hand the medicine to p02", "Service #1 completed")) {
                assertTrue(done.contains(reply), "missing on screen: " + reply + "\n" + done);
            }
            assertInputLine(t, "people");
            t.press("Enter");
            t.awaitText("doctor A. Matin", 30); // the people list: the typed-ahead line ran
            noRowMixesPromptAndOutput(t.rows());

            t.typeLine("request info p03 femaleWard maleWard");
            t.awaitText("request 2 accepted", 30);
            // Ctrl-D on an empty line with a request waiting asks first; a second Ctrl-D leaves.
            t.press("C-d");
            t.awaitText("press Ctrl-D again to leave anyway", 30);
            t.press("C-d");
            String end = t.awaitText("EXIT=0", 60);
            assertTrue(end.contains("KBH console closed."), end);
        }
    }

    /** The last row with text is the prompt with what was typed, the cursor right after it. */
    private static void assertInputLine(TmuxTerminal t, String typed) throws Exception {
        List<String> screen = t.screen();
        int last = screen.size() - 1;
        while (last > 0 && screen.get(last).isBlank()) {
            last--;
        }
        assertEquals("kbh> " + typed, screen.get(last).stripTrailing(), "the input line, in:\n" + String.join("\n", screen));
        assertTrue(screen.get(last - 1).matches("\\[\\d\\d:\\d\\d:\\d\\d] .*\\(n01\\)"),
                "the status row above the input line: " + screen.get(last - 1));
        int[] cursor = t.cursor();
        assertEquals(last, cursor[0], "cursor row");
        assertEquals(("kbh> " + typed).length(), cursor[1], "cursor column");
    }

    /** A garbled screen writes output over the prompt: "kbh> 2:38] going to ...". */
    private static void noRowMixesPromptAndOutput(List<String> rows) {
        for (String r : rows) {
            if (r.startsWith("kbh> ")) {
                String typed = r.substring(5);
                assertTrue(typed.matches("[a-z][a-zA-Z0-9 ]*"), "a prompt row with output on it: '" + r + "'");
            }
            assertTrue(!r.contains("kbh>") || r.startsWith("kbh>"), "a prompt in the middle of a row: '" + r + "'");
        }
    }

    private static List<String> kbh(String... args) {
        List<String> cmd = new java.util.ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-Duser.home=" + System.getProperty("java.io.tmpdir"), "-cp",
                System.getProperty("java.class.path"), "-Dkbh.home=" + System.getProperty("kbh.home", "."), "kbh.cli.Kbh"));
        cmd.addAll(List.of(args));
        return cmd;
    }
}
