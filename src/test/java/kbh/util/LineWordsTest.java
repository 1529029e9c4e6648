package kbh.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/** Lines split into words by JLine's parser, as the console and the scenario reader need them. */
class LineWordsTest {
    @Test
    void theConsoleGroupsQuotedPhrasesOfEitherQuote() {
        assertEquals(Optional.of(List.of("R", "guide", "p03", "Doctors Room", "VIP Cabin")),
                LineWords.TYPED.split("R guide p03 \"Doctors Room\" 'VIP Cabin'"));
        assertEquals(Optional.of(List.of("st")), LineWords.TYPED.split("  st \t"));
        assertEquals(Optional.of(List.of()), LineWords.TYPED.split("   "));
        assertEquals(Optional.of(List.of("request", "it\"s", "C:\\ward")),
                LineWords.TYPED.split("request 'it\"s' C:\\ward"), "a quote inside the other kind, a backslash: letters");
        assertEquals(Optional.of(List.of("x", "y")), LineWords.TYPED.split("x \"\" y"), "an empty quoted word is none");
        assertEquals(Optional.of(List.of("places", "#3")), LineWords.TYPED.split("places #3"), "no comments typed");
    }

    @Test
    void aQuoteLeftOpenIsNoLine() {
        assertTrue(LineWords.TYPED.split("request guide \"Female").isEmpty());
        assertTrue(LineWords.TYPED.split("request guide 'Female").isEmpty());
        assertTrue(LineWords.SCRIPT.split("at 1 request n01 \"deliverMedicine p02").isEmpty());
    }

    @Test
    void aScenarioLineHasHashCommentsOutsideQuotesOnlyAndApostrophesAsLetters() {
        assertEquals(Optional.of(List.of("at", "5", "request", "Ward #3", "Secretary's")),
                LineWords.SCRIPT.split("at 5 request \"Ward #3\" Secretary's # the third \"ward"));
        assertEquals(Optional.of(List.of()), LineWords.SCRIPT.split("# only a comment, with a \" in it"));
        assertEquals(Optional.of(List.of("x")), LineWords.SCRIPT.split("x# glued"));
    }
}
