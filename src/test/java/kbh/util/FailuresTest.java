package kbh.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.NoSuchFileException;
import java.util.HashMap;
import java.util.Map;
import java.util.concurrent.CompletionException;
import org.junit.jupiter.api.Test;

/** Java's own exception texts never reach a person; KBH's own sentences do (issue 15, defect 10). */
class FailuresTest {
    @Test
    void aNullPointerIsNamedAsAnInternalErrorWithoutJavasText() {
        Map<String, String> none = null;
        RuntimeException npe;
        try {
            none.get("x");
            throw new AssertionError("unreachable");
        } catch (NullPointerException e) {
            npe = e;
        }
        String line = Failures.describe(new CompletionException(npe));
        assertTrue(!line.contains("Cannot invoke") && !line.contains("java.util"), line);
        assertTrue(line.startsWith("an internal error in KBH (NullPointerException in FailuresTest."), line);
        assertTrue(line.endsWith("run with --debug for the details, and please report it"), line);
    }

    @Test
    void kbhsOwnSentencesPassThroughTheWrappers() {
        IllegalArgumentException ours = new IllegalArgumentException("--speed must be finite, not NaN");
        assertEquals("--speed must be finite, not NaN", Failures.describe(new CompletionException(ours)));
        assertEquals("the folder /x does not exist; create it first",
                Failures.describe(new NoSuchFileException("/x/y.png", null, "the folder /x does not exist; create it first")));
    }

    @Test
    void anEmptyOrJdkThrownReasonIsNeverPrintedAsIs() {
        assertTrue(Failures.describe(new IllegalStateException()).startsWith("an internal error in KBH"));
        IllegalArgumentException fromJdk;
        try {
            new HashMap<String, String>(-1);
            throw new AssertionError("unreachable");
        } catch (IllegalArgumentException e) {
            fromJdk = e;
        }
        String line = Failures.describe(fromJdk);
        assertTrue(line.startsWith("an internal error in KBH (IllegalArgumentException in FailuresTest."), line);
        assertTrue(Failures.describe(new RuntimeException("\u001b[31mred")).startsWith("an internal error"));
    }
}
