package kbh.util;

import java.util.List;
import java.util.Optional;
import org.jline.reader.EOFError;
import org.jline.reader.Parser;
import org.jline.reader.impl.DefaultParser;

/**
 * Splits a line a person wrote into words, with JLine's parser: blanks separate words, quotes keep a
 * phrase with spaces in one word ({@code "Female Ward"}) and are not part of it. A backslash is a plain
 * character (a place label may hold one), and an empty quoted word ({@code ""}) is no word.
 */
public final class LineWords {
    /** The HRI console's lines: "..." and '...' both quote. */
    public static final LineWords TYPED = new LineWords(new char[] {'"', '\''}, new String[0]);
    /** A scenario file's lines: only "..." quotes (Secretary's is one word), and # outside quotes starts a comment. */
    public static final LineWords SCRIPT = new LineWords(new char[] {'"'}, new String[] {"#"});

    private final char[] quotes;
    private final String[] commentStarts;

    private LineWords(char[] quotes, String[] commentStarts) {
        this.quotes = quotes;
        this.commentStarts = commentStarts;
    }

    /** @return the words of the line (none for a blank or comment line), or empty when a quote is not closed */
    public Optional<List<String>> split(String line) {
        // A parser of its own for each line: the console's and the scenario's threads may split at once.
        DefaultParser parser = new DefaultParser();
        parser.setQuoteChars(quotes.clone());
        parser.setEscapeChars(new char[0]);
        parser.setLineCommentDelims(commentStarts.clone());
        parser.setEofOnUnclosedQuote(true);
        try {
            // Cursor 0: JLine adds an empty "word being typed" at the cursor when it is after a blank.
            List<String> words = parser.parse(line, 0, Parser.ParseContext.ACCEPT_LINE).words();
            return Optional.of(words.stream().filter(w -> !w.isEmpty()).toList());
        } catch (EOFError unclosedQuote) {
            return Optional.empty();
        }
    }
}
