package kbh.supervisor;

/**
 * The door reads a form's words before the Policy-Base does. SWI-Prolog, through JPL, takes no character beyond
 * U+FFFF intact (an emoji reached the planner as something else: a "for" of 😀 was accepted and planned where
 * "nobody" is refused), a control character or a terminal escape has no place in an id, a place or a category
 * and would reach every console that prints it, and a 5,000-character category is no category: each is refused
 * here, for every front-end, with the field it is in.
 */
final class FormText {
    /** The longest field taken: ids, place and service words and office categories are a few words at most. */
    static final int MAX_CHARS = 64;

    private FormText() {
    }

    /** @return why the form's words cannot go to the Policy-Base, or null when they can */
    static String problem(RequestForm f) {
        String why = problem("service", f.service());
        why = why != null ? why : problem("for", f.requestedFor());
        why = why != null ? why : problem("from", f.from());
        why = why != null ? why : problem("to", f.to());
        return why != null ? why : f.item() == null ? null : problem("item category", f.item().category());
    }

    private static String problem(String field, String text) {
        if (text == null) {
            return null;
        }
        if (text.length() > MAX_CHARS) {
            return "the field '" + field + "' is " + text.length() + " characters long; it takes at most " + MAX_CHARS;
        }
        for (int i = 0; i < text.length(); i = text.offsetByCodePoints(i, 1)) {
            int c = text.codePointAt(i);
            if (c > 0xFFFF) {
                return "the field '" + field + "' holds " + code(c) + ", a character beyond U+FFFF that the"
                        + " Policy-Base cannot read; use letters, digits and punctuation";
            }
            if (Character.isISOControl(c) || Character.isSurrogate((char) c) || c == 0x2028 || c == 0x2029) {
                return "the field '" + field + "' holds the control character " + code(c) + "; it takes letters,"
                        + " digits and punctuation";
            }
        }
        return null;
    }

    private static String code(int c) {
        return String.format("U+%04X", c);
    }
}
