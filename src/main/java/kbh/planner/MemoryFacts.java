package kbh.planner;

import java.util.List;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * The Memory Manager's experiences as knowledge: the dynamic facts of the Prolog module {@code memory_facts},
 * replaced before each planning call. A Policy-Base that imports them (the example
 * {@code examples/office-learns-absence}) plans with them; the bundled ones never look.
 *
 * <pre>
 * memory_facts:leg_duration(From, To, MeanSeconds, Count).
 * memory_facts:absence_rate(Person, HourOfDay, Rate, Count).
 * memory_facts:recent_hand_over(Person, Ago, present|absent).   % Ago 1 = the most recent attempt
 * </pre>
 */
public final class MemoryFacts {
    /** The module the facts live in. */
    public static final String MODULE = "memory_facts";

    /** leg_duration/4. */
    public record LegDuration(String from, String to, double meanSeconds, int count) {
    }

    /** absence_rate/4. */
    public record AbsenceRate(String person, int hourOfDay, double rate, int count) {
    }

    /** recent_hand_over/3. */
    public record RecentHandOver(String person, int ago, boolean present) {
    }

    private final KBPlanner kb;

    public MemoryFacts(KBPlanner kb) {
        this.kb = kb;
    }

    /** Replaces all three predicates (call it on the planner thread, between two planning calls). */
    public void replace(List<LegDuration> legs, List<AbsenceRate> absences, List<RecentHandOver> recent) {
        kb.replaceFacts(MODULE, "leg_duration", 4, legs.stream().map(l -> fact("leg_duration",
                Terms.atom(l.from()), Terms.atom(l.to()), new org.jpl7.Float(l.meanSeconds()),
                Terms.integer(l.count()))).toList());
        kb.replaceFacts(MODULE, "absence_rate", 4, absences.stream().map(a -> fact("absence_rate",
                Terms.atom(a.person()), Terms.integer(a.hourOfDay()), new org.jpl7.Float(a.rate()),
                Terms.integer(a.count()))).toList());
        kb.replaceFacts(MODULE, "recent_hand_over", 3, recent.stream().map(r -> fact("recent_hand_over",
                Terms.atom(r.person()), Terms.integer(r.ago()), Terms.atom(r.present() ? "present" : "absent")))
                .toList());
    }

    private static Term fact(String name, Term... args) {
        return new Compound(name, args);
    }
}
