package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Nothing from a person's files reaches the terminal raw (issue 15, defect
 * 10): an escape sequence in a place name is shown escaped, and an include
 * of a file that is not a world does not echo its contents.
 */
class PrintableOutputTest {
    @Test
    void terminalEscapesInAWorldAreShownEscaped(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("ansi.world");
        Files.writeString(f, "position ( name \"r0\" pose [ 0 0 0 0 ] )\nplace ( name \"a\u001b[31mRED\" pose [ 1 0 0 0 ] )\n"
                + "place ( name \"a\u001b[31mRED\" pose [ 2 0 0 0 ] )\n");
        CliRunner r = CliRunner.run("world", "places", f.toString());
        assertEquals(2, r.code(), r.err());
        assertFalse(r.err().contains("\u001b"), "a raw escape reached the terminal: " + r.err());
        assertTrue(r.err().contains("a\\u001b[31mRED"), r.err());
    }

    @Test
    void anIncludeOfAnotherKindOfFileEchoesNothingOfIt(@TempDir Path dir) throws Exception {
        Path secret = dir.resolve("accounts.txt");
        Files.writeString(secret, "alice:x:1000:1000:Alice Smith:/home/alice:/bin/bash\nbob:hunter2:secret\n");
        Path f = dir.resolve("inc.world");
        Files.writeString(f, "include \"" + secret + "\"\nposition ( name \"r0\" pose [ 0 0 0 0 ] )\n");
        PrintStream saved = System.err;
        ByteArrayOutputStream log = new ByteArrayOutputStream();
        System.setErr(new PrintStream(log, true, StandardCharsets.UTF_8));
        CliRunner r;
        try {
            r = CliRunner.run("world", "places", f.toString());
        } finally {
            System.setErr(saved);
        }
        String all = r.out() + r.err() + log.toString(StandardCharsets.UTF_8);
        assertFalse(all.contains("hunter2") || all.contains("/home/alice"), "the included file leaked: " + all);
    }
}
