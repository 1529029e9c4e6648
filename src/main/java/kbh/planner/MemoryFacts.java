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
    /** What each predicate was last given, so that one the new experience left as it was is not written again. */
    private List<LegDuration> legsWritten;
    private List<AbsenceRate> absencesWritten;
    private List<RecentHandOver> recentWritten;

    public MemoryFacts(KBPlanner kb) {
        this.kb = kb;
    }

    /**
     * Replaces the predicates whose facts changed since the last call (call it on the planner thread, between two
     * planning calls): a hand-over changes the recent hand-overs and perhaps an absence rate, not the legs.
     */
    public void replace(List<LegDuration> legs, List<AbsenceRate> absences, List<RecentHandOver> recent) {
        if (!legs.equals(legsWritten)) {
            kb.replaceFacts(MODULE, "leg_duration", 4, legs.stream().map(l -> fact("leg_duration",
                    Terms.atom(l.from()), Terms.atom(l.to()), new org.jpl7.Float(l.meanSeconds()),
                    Terms.integer(l.count()))).toList());
            legsWritten = List.copyOf(legs);
        }
        if (!absences.equals(absencesWritten)) {
            kb.replaceFacts(MODULE, "absence_rate", 4, absences.stream().map(a -> fact("absence_rate",
                    Terms.atom(a.person()), Terms.integer(a.hourOfDay()), new org.jpl7.Float(a.rate()),
                    Terms.integer(a.count()))).toList());
            absencesWritten = List.copyOf(absences);
        }
        if (!recent.equals(recentWritten)) {
            kb.replaceFacts(MODULE, "recent_hand_over", 3, recent.stream().map(r -> fact("recent_hand_over",
                    Terms.atom(r.person()), Terms.integer(r.ago()), Terms.atom(r.present() ? "present" : "absent")))
                    .toList());
            recentWritten = List.copyOf(recent);
        }
    }

    private static Term fact(String name, Term... args) {
        return new Compound(name, args);
    }
}
