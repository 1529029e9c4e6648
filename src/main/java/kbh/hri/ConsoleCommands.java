package kbh.hri;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import kbh.util.LineWords;

/**
 * The HRI Panel's command language: splits a typed line into a command and its
 * arguments (quotes group words, as in "Female Ward") and maps the short
 * aliases a nurse or secretary would guess onto the command names.
 */
public final class ConsoleCommands {
    /** A parsed line: the canonical command and its arguments. */
    public record Line(String command, List<String> args) {
    }

    /** The outcome of parsing: a line, or one sentence saying what is wrong. */
    public record Parsed(Line line, String error) {
        static Parsed ok(Line l) {
            return new Parsed(l, null);
        }

        static Parsed bad(String why) {
            return new Parsed(null, why);
        }
    }

    private static final Map<String, List<String>> ALIASES = new LinkedHashMap<>();

    static {
        ALIASES.put("login", List.of("l", "user", "iam"));
        ALIASES.put("request", List.of("r", "req", "add"));
        ALIASES.put("schedule", List.of("sched", "plan"));
        ALIASES.put("reschedule", List.of("resched", "replan"));
        ALIASES.put("start", List.of("go", "run"));
        ALIASES.put("stop", List.of("halt"));
        ALIASES.put("brake", List.of("b"));
        ALIASES.put("release", List.of("rel", "resume", "continue"));
        ALIASES.put("status", List.of("st", "s", "where"));
        ALIASES.put("people", List.of("users", "persons", "who"));
        ALIASES.put("places", List.of("rooms", "locations", "pl"));
        ALIASES.put("cancel", List.of("c", "del", "delete"));
        ALIASES.put("received", List.of("recv", "got"));
        ALIASES.put("why", List.of("explain", "y"));
        ALIASES.put("wait", List.of("w"));
        ALIASES.put("help", List.of("h", "?"));
        ALIASES.put("quit", List.of("exit", "q", "bye"));
    }

    /** The longest word taken for a mistyped command (and quoted whole in the answer). */
    private static final int MAX_TYPO_LENGTH = kbh.util.Typos.MAX_TYPO_LENGTH;

    /** The command names, in the order help lists them. */
    public static final List<String> NAMES = List.copyOf(ALIASES.keySet());

    private ConsoleCommands() {
    }

    /** @return the canonical name of a command or alias, or null when it is none */
    public static String canonical(String word) {
        String w = word.toLowerCase(Locale.ROOT);
        for (Map.Entry<String, List<String>> e : ALIASES.entrySet()) {
            if (e.getKey().equals(w) || e.getValue().contains(w)) {
                return e.getKey();
            }
        }
        return null;
    }

    /** @return the aliases of a command */
    public static List<String> aliases(String command) {
        return ALIASES.getOrDefault(command, List.of());
    }

    /** @return the parsed line; a blank line parses to null line and null error */
    public static Parsed parse(String text) {
        Optional<List<String>> split = LineWords.TYPED.split(text);
        if (split.isEmpty()) {
            return Parsed.bad("a quote is not closed: write a name with spaces as \"Female Ward\"");
        }
        List<String> words = split.get();
        if (words.isEmpty()) {
            return new Parsed(null, null);
        }
        String name = canonical(words.get(0));
        if (name == null) {
            String typed = words.get(0);
            // A mistyped command is a short word; the edit distance of a pasted page would take seconds.
            String guess = typed.length() <= MAX_TYPO_LENGTH ? closest(typed) : null;
            // Shown, not echoed: what was typed may hold terminal escapes; a pasted page is cut.
            String shown = typed.length() <= MAX_TYPO_LENGTH ? typed : typed.substring(0, MAX_TYPO_LENGTH) + "...";
            return Parsed.bad("unknown command '" + kbh.util.Printable.inLine(shown) + "'"
                    + (guess != null ? "; did you mean " + guess + "?" : ".")
                    + " Commands: " + String.join(", ", NAMES) + " (help explains them)");
        }
        return Parsed.ok(new Line(name, List.copyOf(words.subList(1, words.size()))));
    }

    /** @return the command name nearest to a mistyped word (edit distance 2 or less), or null */
    static String closest(String word) {
        return kbh.util.Typos.closest(word, NAMES);
    }
}
