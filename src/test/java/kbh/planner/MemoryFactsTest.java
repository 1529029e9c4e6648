package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import kbh.planner.MemoryFacts.AbsenceRate;
import kbh.planner.MemoryFacts.LegDuration;
import kbh.planner.MemoryFacts.RecentHandOver;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/** The memory's facts are written where they changed, and the Policy-Base then holds exactly the new ones (issue 28). */
class MemoryFactsTest {
    @Test
    void onlyThePredicatesThatChangedAreWrittenAgain() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        MemoryFacts facts = new MemoryFacts(kb);
        List<LegDuration> legs = List.of(new LegDuration("nursesRoom", "maleWard", 41.5, 3),
                new LegDuration("maleWard", "femaleWard", 20.0, 1));
        List<AbsenceRate> absences = List.of(new AbsenceRate("p02", 10, 0.5, 2));
        List<RecentHandOver> recent = List.of(new RecentHandOver("p02", 1, false));
        long before = kb.factsWritten();
        facts.replace(legs, absences, recent);
        assertEquals(before + 4, kb.factsWritten(), "the first call writes every predicate");

        List<RecentHandOver> more = List.of(new RecentHandOver("p02", 1, true), new RecentHandOver("p02", 2, false));
        facts.replace(List.copyOf(legs), absences, more);
        assertEquals(before + 6, kb.factsWritten(), "only the recent hand-overs changed");
        assertEquals(2, count(kb, "memory_facts:leg_duration(_, _, _, _)"));
        assertEquals(1, count(kb, "memory_facts:absence_rate(_, _, _, _)"));
        assertEquals(1, count(kb, "memory_facts:recent_hand_over(p02, 1, present)"));
        assertEquals(2, count(kb, "memory_facts:recent_hand_over(_, _, _)"));

        facts.replace(legs, List.of(), more);
        assertEquals(0, count(kb, "memory_facts:absence_rate(_, _, _, _)"), "an emptied predicate is emptied");
        assertEquals(2, count(kb, "memory_facts:leg_duration(_, _, _, _)"));
    }

    private static int count(KBPlanner kb, String goal) {
        return kb.once("aggregate_all(count, " + goal + ", N)").get("N").intValue();
    }
}
