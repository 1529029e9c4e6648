package kbh.hri;

import java.util.List;
import java.util.Locale;
import kbh.supervisor.Request;

/**
 * How the office's HRI Panel reads an object's attributes after its receiver
 * ("confidential", "urgent yes", "regular"), for the robot's own console and
 * for one connected to a server.
 */
final class OfficeWords {
    /** The words read: the item, or the sentence saying which word is wrong. */
    record Parsed(Request.Item item, String error) {
    }

    static final String USAGE = "request CATEGORY RECEIVER [confidential] [urgent]";
    static final String EXAMPLE = "request Mail kim urgent";
    static final List<String> ATTRIBUTES = List.of("confidential", "urgent", "regular");

    private OfficeWords() {
    }

    /** @param words the words after the receiver */
    static Parsed item(String category, List<String> words) {
        boolean confidential = false;
        boolean urgent = false;
        for (int i = 0; i < words.size(); i++) {
            String w = words.get(i).toLowerCase(Locale.ROOT);
            // The thesis's HRI Panel asks "confidential? yes/no": a yes or no may follow the word.
            Boolean answer = i + 1 < words.size() ? yesNo(words.get(i + 1)) : null;
            boolean value = answer == null || answer;
            if (answer != null) {
                i++;
            }
            switch (w) {
                case "confidential", "conf", "c" -> confidential = value;
                case "urgent", "u" -> urgent = value;
                case "regular", "r" -> { }
                default -> {
                    return new Parsed(null, "unknown word '" + words.get(i) + "' after the receiver: say confidential,"
                            + " urgent or regular (each may be followed by yes or no), e.g. " + EXAMPLE);
                }
            }
        }
        return new Parsed(new Request.Item(category, confidential, urgent), null);
    }

    /** @return "Mail for kim, confidential, not urgent" */
    static String describe(Request.Item item, String receiver) {
        return item.category() + " for " + receiver + ", " + (item.confidential() ? "confidential" : "not confidential")
                + ", " + (item.urgent() ? "urgent" : "not urgent");
    }

    private static Boolean yesNo(String w) {
        return switch (w.toLowerCase(Locale.ROOT)) {
            case "yes", "y", "1", "true" -> Boolean.TRUE;
            case "no", "n", "0", "false" -> Boolean.FALSE;
            default -> null;
        };
    }
}
