package kbh.memory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.time.LocalDate;
import java.util.List;
import java.util.Map;
import kbh.world.Place;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The Long-Term Memory on a real SQLite file: what it learns, what it forgets, and the ETAs it gives. */
class LongTermMemoryTest {
    private static final LocalDate TODAY = LocalDate.of(2026, 12, 15);

    @TempDir
    Path dir;

    private static Experience delivery(int shift, long id, String receiver, boolean present, Experience.Leg... legs) {
        long end = legs[legs.length - 1].simEndMs();
        return new Experience(shift, id, "deliverObject", "secretary", receiver, present ? "completed" : "failed",
                present ? null : receiver + " is not present", 0, end, List.of(legs),
                List.of(new Experience.HandOver(receiver, present, end)), List.of(), List.of(), List.of());
    }

    private static Experience.Leg leg(String from, String to, long start, long end) {
        return new Experience.Leg(from, to, 10, 10, start, end, "arrived");
    }

    @Test
    void learnsTheMeanOfEachLegAndCountsALegSharedByTwoExperiencesOnce() {
        try (LongTermMemory ltm = LongTermMemory.open(dir.resolve("m.sqlite"))) {
            assertEquals(1, ltm.nextShift());
            Experience.Leg shared = leg("desk", "8408", 5_000, 41_000);
            ltm.archive(delivery(1, 1, "kim", false, shared), TODAY);
            ltm.archive(delivery(1, 2, "lee", true, shared), TODAY); // one visit served both
            ltm.archive(delivery(2, 1, "kim", true, leg("desk", "8408", 5_000, 45_000)), TODAY);
            ltm.archive(delivery(2, 2, "park", true, new Experience.Leg("8408", "8410", 14, 3, 45_000, 50_000,
                    "blocked")), TODAY);
            Recall.LegDuration d = ltm.legDuration("desk", "8408");
            assertEquals(38.0, d.meanSeconds(), 1e-9); // (36 + 40) / 2: the shared leg once
            assertEquals(2, d.count());
            assertNull(ltm.legDuration("8408", "8410"), "a blocked leg teaches no duration");
            assertEquals(3, ltm.nextShift());
            List<Recall.RecentHandOver> kim = ltm.recentHandOvers(10).stream().filter(r -> r.person().equals("kim"))
                    .toList();
            assertEquals(List.of(new Recall.RecentHandOver("kim", 1, true), new Recall.RecentHandOver("kim", 2, false)),
                    kim, "most recent first");
            Recall.AbsenceRate rate = ltm.absenceRates().stream().filter(a -> a.person().equals("kim")).findFirst()
                    .orElseThrow();
            assertEquals(0.5, rate.rate(), 1e-9);
            assertEquals(2, rate.count());
            // Forgetting kim takes the leg's counted copy; lee's copy of the same leg is learned from now.
            assertEquals(2, ltm.forgetPerson("kim"));
            Recall.LegDuration left = ltm.legDuration("desk", "8408");
            assertEquals(36.0, left.meanSeconds(), 1e-9);
            assertEquals(1, left.count());
        }
    }

    @Test
    void forgettingAPersonLeavesThoseWhoseIdsContainTheirs() {
        try (LongTermMemory ltm = LongTermMemory.open(dir.resolve("m.sqlite"))) {
            ltm.archive(delivery(1, 1, "p0", false, leg("desk", "8408", 0, 10_000)), TODAY);
            ltm.archive(delivery(1, 2, "p01", false, leg("desk", "8410", 0, 12_000)), TODAY); // reason "p01 is not present"
            ltm.archive(delivery(1, 3, "kim", false, leg("desk", "8406", 0, 9_000)), TODAY);
            assertEquals(1, ltm.forgetPerson("p0"));
            assertEquals(java.util.Set.of("p01", "kim"), java.util.Set.copyOf(ltm.absenceRates().stream()
                    .map(Recall.AbsenceRate::person).toList()), "only p0 is forgotten");
        }
    }

    @Test
    void aPersonIsNamedAsAWordNotAsAPartOfOne() {
        assertTrue(PersonMentions.names("p0 is not present", "p0"));
        assertTrue(PersonMentions.names("cancelled by p0.", "p0"));
        assertTrue(!PersonMentions.names("p01 is not present", "p0"));
        assertTrue(!PersonMentions.names("xp0", "p0"));
        assertTrue(!PersonMentions.names(null, "p0"));
    }

    @Test
    void retentionPrunesOnlyWhatIsOlderThanTheLimit() {
        Path file = dir.resolve("old.sqlite");
        try (LongTermMemory ltm = LongTermMemory.open(file)) {
            ltm.archive(delivery(1, 1, "kim", true, leg("desk", "8408", 0, 1000)), TODAY.minusDays(91));
            ltm.archive(delivery(1, 2, "kim", true, leg("desk", "8408", 0, 1000)), TODAY.minusDays(90));
        }
        try (MemoryManager m = MemoryManager.open(file, 90, () -> TODAY)) {
            assertEquals(1, m.pruned());
            assertEquals(List.of(2L), m.stored().stream().map(s -> s.experience().requestId()).toList());
        }
        try (LongTermMemory ltm = LongTermMemory.open(file)) {
            assertEquals(1, ltm.forgetBefore(TODAY));
            assertTrue(ltm.experiences().isEmpty());
            assertThrows(IllegalArgumentException.class, () -> ltm.prune(0, TODAY));
        }
    }

    @Test
    void etaUsesLearnedDurationsAndTheStraightLineOnlyWhereNothingIsKnown() {
        try (MemoryManager m = MemoryManager.open(dir.resolve("eta.sqlite"), 90, () -> TODAY)) {
            m.recorder().opened(1, "deliverObject", "secretary", "kim", 0);
            m.recorder().leg(List.of(1L), leg("desk", "8408", 5_000, 41_000));
            m.recorder().ended(1, "completed", null, 41_000);
            Map<String, Place> places = Map.of("desk", new Place("desk", 0, "Desk", 0, 0, 0),
                    "8408", new Place("8408", 8408, "Room 8408", 10, 0, 0),
                    "8410", new Place("8410", 8410, "Room 8410", 16, 0, 0));
            EtaEstimator eta = new EtaEstimator(m.stm(), places::get, 0.5);
            Map<Long, Eta> out = eta.estimate(new EtaEstimator.Position("desk", 1_000, -1), List.of(
                    new EtaEstimator.Stop("8408", List.of(7L)), new EtaEstimator.Stop("8410", List.of(8L))));
            assertEquals(1_000 + 36_000, out.get(7L).simMs());
            assertTrue(out.get(7L).fromExperience());
            assertEquals(1_000 + 36_000 + 12_000, out.get(8L).simMs(), "6 m at 0.5 m/s where nothing is known");
            assertEquals("from experience for 1 of 2 legs (1 leg driven before), straight line for the rest",
                    out.get(8L).source());
            // Half-way through the learned leg, half of it is left.
            Map<Long, Eta> driving = eta.estimate(new EtaEstimator.Position("desk", 23_000, 5_000), List.of(
                    new EtaEstimator.Stop("8408", List.of(7L))));
            assertEquals(41_000, driving.get(7L).simMs());
        }
    }
}
