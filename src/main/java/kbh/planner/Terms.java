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

    /** @return an atom term */
    public static Term atom(String s) {
        return new Atom(s);
    }

    /** @return an integer term */
    public static Term integer(long n) {
        return new org.jpl7.Integer(n);
    }
}
