package kbh.util;

import java.util.Collection;
import java.util.Iterator;

/** Minimal JSON writing for KBH's machine-readable output (no dependency needed for flat objects). */
public final class Json {
    private Json() {
    }

    /** @return s as a JSON string literal, or null */
    public static String string(String s) {
        if (s == null) {
            return "null";
        }
        StringBuilder b = new StringBuilder("\"");
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '"' -> b.append("\\\"");
                case '\\' -> b.append("\\\\");
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '\t' -> b.append("\\t");
                default -> {
                    if (c < 0x20) {
                        b.append(String.format("\\u%04x", (int) c));
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        return b.append('"').toString();
    }

    /** @return a JSON array of strings */
    public static String strings(Collection<String> items) {
        StringBuilder b = new StringBuilder("[");
        for (Iterator<String> it = items.iterator(); it.hasNext();) {
            b.append(string(it.next())).append(it.hasNext() ? "," : "");
        }
        return b.append(']').toString();
    }

    /** @return a JSON array of numbers */
    public static String numbers(Collection<? extends Number> items) {
        StringBuilder b = new StringBuilder("[");
        for (Iterator<? extends Number> it = items.iterator(); it.hasNext();) {
            b.append(it.next()).append(it.hasNext() ? "," : "");
        }
        return b.append(']').toString();
    }
}
