package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import org.jpl7.Atom;
import org.jpl7.Term;

/** Conversions between JPL terms and Java values, kept in one place. */
public final class Terms {
    private Terms() {
    }

    /** @return the text of an atom, string or number term */
    public static String text(Term t) {
        if (t instanceof Atom) { // JPL 7 gives strings as Atoms of type "string"
            return t.name();
        }
        if (t.isInteger()) {
            return t.bigValue().toString();
        }
        if (t.isFloat()) {
            return Double.toString(t.doubleValue());
        }
        return t.toString();
    }

    /** @return the elements of a Prolog list as texts */
    public static List<String> strings(Term list) {
        List<String> out = new ArrayList<>();
        for (Term t : list.listToTermArray()) {
            out.add(text(t));
        }
        return out;
    }

    /** @return the elements of a Prolog list as terms */
    public static List<Term> list(Term list) {
        return List.of(list.listToTermArray());
    }

    /**
     * JPL 7.6.1 cannot carry a character beyond U+FFFF (an emoji, a rare CJK ideograph) between Java and
     * Prolog: from Java it raises representation_error(code_point), from Prolog it arrives as another character.
     *
     * @return where the first such character (or a lone surrogate) is in the text, or -1 when there is none
     */
    public static int uncarriedAt(String text) {
        for (int i = 0; i < text.length(); i++) {
            if (Character.isSurrogate(text.charAt(i))) {
                return i;
            }
        }
        return -1;
    }

    /** @return why the character at {@code at} (found by {@link #uncarriedAt}) cannot be used, in words */
    static String uncarriedWhy(String text, int at) {
        return String.format("it holds the character U+%04X (beyond U+FFFF, such as an emoji), which KBH's Prolog"
                + " bridge (JPL 7.6.1) cannot carry", text.codePointAt(at));
    }

    /**
     * The deepest bracket nesting handed to SWI-Prolog's reader. Its reader recurses on the C stack of the
     * Prolog thread, and under JPL its own C-stack check does not catch the overflow: a file of 120,000 nested
     * brackets killed the JVM (exit 139), 60,000 did not. The facts' own limit (64 levels, kbh_java.pl) is
     * checked after reading; this one only keeps the reader alive, so quotes are not told apart.
     */
    static final int MAX_READ_NESTING = 10_000;

    /** @return where the text's brackets first nest deeper than {@link #MAX_READ_NESTING}, or -1 */
    static int tooDeepAt(String text) {
        int depth = 0;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '(' || c == '[' || c == '{') {
                if (++depth > MAX_READ_NESTING) {
                    return i;
                }
            } else if ((c == ')' || c == ']' || c == '}') && depth > 0) {
                depth--;
            }
        }
        return -1;
    }

    /** What KBH says of a text that {@link #tooDeepAt} refuses. */
    static String tooDeepWhy() {
        return String.format(java.util.Locale.ROOT, "brackets nested more than %,d deep: a fact here needs a few",
                MAX_READ_NESTING);
    }

    /** @return an atom term */
    public static Term atom(String s) {
        return new Atom(s);
    }

    /** @return a Prolog list of integers */
    public static Term integers(java.util.List<Long> ns) {
        Term[] ts = new Term[ns.size()];
        for (int i = 0; i < ts.length; i++) {
            ts[i] = integer(ns.get(i));
        }
        return Term.termArrayToList(ts);
    }

    /** @return the integers of a Prolog list, in order, as a set */
    public static java.util.Set<Long> longs(Term list) {
        java.util.Set<Long> out = new java.util.LinkedHashSet<>();
        for (Term t : list(list)) {
            out.add(t.longValue());
        }
        return out;
    }

    /** @return an integer term */
    public static Term integer(long n) {
        return new org.jpl7.Integer(n);
    }
}
