package kbh.planner;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The request form as the setting contract's form/1 lays it out: the fields a console line gives in order, the
 * flags that may follow them, and the slots the form fills itself. Every front-end draws its form from it (the
 * consoles' help, completion and reading of a request line; {@code GET /api/form} and the web panel's fields), so
 * a setting's form is the Policy-Base's, not Java's.
 *
 * @param fields the typed fields, in order
 * @param flags the words that may follow them (confidential, urgent)
 * @param plain the words that may follow them and set nothing (regular)
 * @param fixed the slots the form fills itself, e.g. service to deliverObject
 */
public record FormLayout(List<Field> fields, List<Flag> flags, List<Plain> plain, Map<String, String> fixed) {
    /** The request slots a field may fill. */
    public static final List<String> FIELD_SLOTS = List.of("service", "for", "from", "to", "category");
    /** The slots a flag may set: an object's attributes. */
    public static final List<String> FLAG_SLOTS = List.of("confidential", "urgent");
    /** Where a field's allowed words come from. */
    public static final List<String> SOURCES = List.of("services", "people", "receivers", "places", "choices");

    /**
     * One field.
     *
     * @param slot the request slot it fills
     * @param word how a console's usage line names it (SERVICE, RECEIVER)
     * @param values where its words come from (one of {@link #SOURCES})
     * @param choices the allowed words, for values {@code choices}; empty otherwise
     * @param help what it is, in the Policy-Base's words
     */
    public record Field(String slot, String word, String values, List<String> choices, String help) {
        public Field {
            choices = List.copyOf(choices);
        }
    }

    /**
     * A word that may follow the fields, alone or with yes or no.
     *
     * @param slot the attribute it sets
     * @param help what it means, in the Policy-Base's words
     */
    public record Flag(String slot, String help) {
    }

    /**
     * A word that may follow the fields and sets nothing: it says so (an office object typed as regular).
     *
     * @param word the word
     * @param help what it means, in the Policy-Base's words
     */
    public record Plain(String word, String help) {
    }

    /**
     * Checks the layout as the Policy-Base gave it.
     *
     * @throws PolicyException naming form/1 and what is wrong with it
     */
    public FormLayout {
        fields = List.copyOf(fields);
        flags = List.copyOf(flags);
        plain = List.copyOf(plain);
        fixed = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(fixed));
        Set<String> slots = new HashSet<>();
        for (Field f : fields) {
            need(FIELD_SLOTS.contains(f.slot()), "a field fills '" + f.slot() + "', not one of " + FIELD_SLOTS);
            need(SOURCES.contains(f.values()), "field " + f.slot() + " takes its words from '" + f.values()
                    + "', not one of " + SOURCES);
            need(!f.word().isBlank() && !f.word().contains(" "), "field " + f.slot() + " needs one word to be named by");
            need(slots.add(f.slot()), "the slot " + f.slot() + " is filled twice");
        }
        for (Flag f : flags) {
            need(FLAG_SLOTS.contains(f.slot()), "a flag sets '" + f.slot() + "', not one of " + FLAG_SLOTS);
            need(slots.add(f.slot()), "the slot " + f.slot() + " is filled twice");
        }
        for (String s : fixed.keySet()) {
            need(FIELD_SLOTS.contains(s), "a fixed slot '" + s + "' is not one of " + FIELD_SLOTS);
            need(slots.add(s), "the slot " + s + " is filled twice");
        }
        need(slots.contains("service"), "no field or fixed(service, S) names the service");
        need(slots.contains("for"), "no field names whom the request is for");
        need(slots.contains("from") == slots.contains("to"), "a form names both from and to, or neither");
        need(flags.isEmpty() || slots.contains("category"), "a flag sets an object's attribute: the form needs a"
                + " category field");
        for (Plain p : plain) {
            need(!p.word().isBlank() && !p.word().contains(" ") && !FLAG_SLOTS.contains(p.word()), "plain word '"
                    + p.word() + "' must be one word, not a flag");
        }
    }

    private static void need(boolean ok, String why) {
        if (!ok) {
            throw new PolicyException("setting_contract:form/1: " + why);
        }
    }

    /** @return the field that fills a slot, or null */
    public Field field(String slot) {
        return fields.stream().filter(f -> f.slot().equals(slot)).findFirst().orElse(null);
    }

    /** @return "request SERVICE FOR FROM TO", "request CATEGORY RECEIVER [confidential] [urgent]" */
    public String usage() {
        List<String> words = new ArrayList<>(List.of("request"));
        fields.forEach(f -> words.add(f.word()));
        flags.forEach(f -> words.add("[" + f.slot() + "]"));
        plain.forEach(p -> words.add("[" + p.word() + "]"));
        return String.join(" ", words);
    }

    /** @return the layout of the contract's answer: a list of field/4, flag/2 and fixed/2 terms */
    static FormLayout of(org.jpl7.Term list) {
        List<Field> fields = new ArrayList<>();
        List<Flag> flags = new ArrayList<>();
        List<Plain> plain = new ArrayList<>();
        Map<String, String> fixed = new LinkedHashMap<>();
        for (org.jpl7.Term t : Terms.list(list)) {
            if (t.hasFunctor("field", 4)) {
                org.jpl7.Term v = t.arg(3);
                boolean listed = v.hasFunctor("choices", 1);
                fields.add(new Field(Terms.text(t.arg(1)), Terms.text(t.arg(2)), listed ? "choices" : Terms.text(v),
                        listed ? Terms.strings(v.arg(1)) : List.of(), Terms.text(t.arg(4))));
            } else if (t.hasFunctor("flag", 2)) {
                flags.add(new Flag(Terms.text(t.arg(1)), Terms.text(t.arg(2))));
            } else if (t.hasFunctor("plain", 2)) {
                plain.add(new Plain(Terms.text(t.arg(1)), Terms.text(t.arg(2))));
            } else if (t.hasFunctor("fixed", 2)) {
                fixed.put(Terms.text(t.arg(1)), Terms.text(t.arg(2)));
            } else {
                throw new PolicyException("setting_contract:form/1: " + t + " is no field/4, flag/2, plain/2 or fixed/2");
            }
        }
        return new FormLayout(fields, flags, plain, fixed);
    }
}
