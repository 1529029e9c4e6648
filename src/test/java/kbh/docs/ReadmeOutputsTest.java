package kbh.docs;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import java.util.stream.Collectors;
import kbh.cli.CliRunner;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/**
 * The README's marked outputs are what the code prints now. Both commands share this JVM: {@code plan office}
 * loads the office Policy-Base here; {@code doctor} starts the same Prolog engine but checks every Policy-Base
 * folder in child {@code swipl} processes, so it loads none in this JVM.
 */
class ReadmeOutputsTest {
    private static final Path README = KbhHome.get().resolve("README.md");

    @Test
    void planOfficeCase3IsShownAsItPrints() throws IOException {
        check("kbh plan office --case 3", 0);
    }

    @Test
    void doctorIsShownAsItPrints() throws IOException {
        check("kbh doctor", 0);
    }

    private static void check(String command, int code) throws IOException {
        Map<String, MarkedOutputs> marked = MarkedOutputs.in(README).stream()
                .collect(Collectors.toMap(MarkedOutputs::command, Function.identity()));
        MarkedOutputs block = marked.get(command);
        assertTrue(block != null, "README.md has no block marked <!-- output: " + command + " --> (it has "
                + marked.keySet() + ")");
        CliRunner run = CliRunner.run(block.args());
        assertEquals(code, run.code(), run.out() + run.err());
        List<String> printed = run.out().lines().map(MarkedOutputs::normalised).toList();
        List<String> shown = block.shown().stream().map(MarkedOutputs::normalised).toList();
        for (int i = 0; i < Math.max(printed.size(), shown.size()); i++) {
            String p = i < printed.size() ? printed.get(i) : "(nothing)";
            String s = i < shown.size() ? shown.get(i) : "(nothing)";
            assertEquals(p, s, "README.md's output of '" + command + "', line " + (i + 1)
                    + " (paste the command's output again):\n" + run.out());
        }
    }
}
