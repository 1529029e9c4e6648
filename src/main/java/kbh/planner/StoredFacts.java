package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * The EDB facts a server keeps in its database ({@code
 * access_policy:stored_facts/3}: the hospital's users, the office's persons
 * and rooms), as Prolog text: read from the Policy-Base, checked one by one,
 * and put back in place of the folder's facts.
 */
public final class StoredFacts {
    /**
     * One stored predicate.
     *
     * @param module e.g. "user_facts"
     * @param name e.g. "user"
     */
    public record Kind(String module, String name, int arity) {
        /** @return e.g. "user_facts:user/5" */
        public String label() {
            return module + ":" + name + "/" + arity;
        }
    }

    /** A fact read from text: written back as Prolog writes it, and its first argument, the key. */
    public record Fact(String text, String key) {
    }

    private final KBPlanner kb;

    public StoredFacts(KBPlanner kb) {
        this.kb = kb;
    }

    /** @return the predicates the Policy-Base says the server keeps; none when it says nothing */
    public List<Kind> kinds() {
        if (!kb.holds("current_predicate(access_policy:stored_facts/3)")) {
            return List.of();
        }
        List<Kind> out = new ArrayList<>();
        for (Term t : Terms.list(kb.once("findall(k(M, N, A), access_policy:stored_facts(M, N, A), L)").get("L"))) {
            out.add(new Kind(Terms.text(t.arg(1)), Terms.text(t.arg(2)), t.arg(3).intValue()));
        }
        return out;
    }

    /** @return the facts of a kind as the Policy-Base holds them now, in order */
    public List<String> current(Kind k) {
        return Terms.strings(kb.once("kbh_java:kbh_facts_text(?, ?, L)", Terms.atom(k.module()), indicator(k))
                .get("L"));
    }

    /**
     * @return the fact read from text
     * @throws PolicyException saying what is wrong with it
     */
    public Fact read(Kind k, String text) {
        int uncarried = Terms.uncarriedAt(text);
        if (uncarried >= 0) {
            throw new PolicyException("'" + shorten(text) + "' is not a fact of " + k.label() + ": "
                    + Terms.uncarriedWhy(text, uncarried));
        }
        if (Terms.tooDeepAt(text) >= 0) {
            throw new PolicyException("'" + shorten(text) + "' is not a fact of " + k.label() + ": "
                    + Terms.tooDeepWhy());
        }
        if (text.indexOf('\0') >= 0) {
            // SWI-Prolog 9.0.4's split_string/4 stops at a NUL: the fact would be read cut short.
            throw new PolicyException("'" + shorten(text) + "' is not a fact of " + k.label()
                    + ": it holds a NUL character (U+0000)");
        }
        Map<String, Term> r = kb.once("kbh_java:kbh_fact_text(?, ?, C, K, E)", new org.jpl7.Atom(text, "string"),
                indicator(k));
        if (r == null) {
            throw new PolicyException("'" + shorten(text) + "' is not a fact of " + k.label() + ": it cannot be read");
        }
        String error = Terms.text(r.get("E"));
        if (!error.isEmpty()) {
            throw new PolicyException("'" + shorten(text) + "' is not a fact of " + k.label() + ": " + error);
        }
        return new Fact(Terms.text(r.get("C")), Terms.text(r.get("K")));
    }

    /** Puts these facts (each checked by {@link #read}) in place of the Policy-Base's facts of the kind. */
    public void replace(Kind k, List<String> texts) {
        Term list = Term.termArrayToList(texts.stream().map(t -> new org.jpl7.Atom(t, "string")).toArray(Term[]::new));
        kb.holds("kbh_java:kbh_replace_facts_text(?, ?, ?)", Terms.atom(k.module()), indicator(k), list);
    }

    /** @return the text as a one-line message quotes it: cut, and its line breaks and control characters shown */
    private static String shorten(String text) {
        String cut = text.length() <= 60 ? text : text.substring(0, 57) + "...";
        return kbh.util.Printable.inLine(cut);
    }

    private static Term indicator(Kind k) {
        return new Compound("/", new Term[] {Terms.atom(k.name()), Terms.integer(k.arity())});
    }
}
