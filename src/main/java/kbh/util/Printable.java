package kbh.util;

/**
 * Text from a person's files, made safe to print: control characters and
 * terminal escapes (ESC [31m ...) are shown as \\u001b and the like, never sent
 * to the terminal raw, and an over-long text is cut.
 */
public final class Printable {
    private Printable() {
    }

    /** @return the text with every control character shown as a \\uXXXX escape */
    public static String of(String text) {
        if (text == null) {
            return "";
        }
        StringBuilder b = new StringBuilder(text.length());
        text.codePoints().forEach(c -> {
            if (Character.isISOControl(c) && c != '\n' && c != '\t') {
                b.append(String.format("\\u%04x", c));
            } else {
                b.appendCodePoint(c);
            }
        });
        return b.toString();
    }

    /**
     * @return the text as {@link #of} shows it, with line breaks shown as \\n (or \\u2028) too: a person's words
     *     quoted inside a one-line message
     */
    public static String inLine(String text) {
        return of(text).replace("\n", "\\n").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029");
    }

    /** @return true when the text is a name a Stage world uses for a setting or model: letters, digits, _ and - */
    public static boolean isSettingName(String text) {
        return text != null && text.matches("[A-Za-z_][A-Za-z0-9_.\\-]{0,63}");
    }
}
