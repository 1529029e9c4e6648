package kbh.memory;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.Statement;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Recall reads kept aggregates; they say what a query over every experience stored says, after experiences are
 * archived (legs shared by two experiences counted once, legs not arrived at, hand-overs in and out of order) and
 * after some are erased (a person forgotten, old ones pruned).
 */
class KeptTotalsTest {
    private static final String[] PLACES = {"a", "b", "c", "d"};
    private static final String[] PEOPLE = {"p1", "p2", "p3"};

    /** The answers recall gave before aggregates were kept: every stored leg and hand-over, grouped. */
    private static List<String> fromEveryExperience(Path file) throws Exception {
        List<String> out = new ArrayList<>();
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + file); Statement s = c.createStatement()) {
            try (ResultSet rs = s.executeQuery("SELECT from_place, to_place, AVG(sim_end_ms - sim_start_ms), COUNT(*)"
                    + " FROM experience_legs WHERE outcome = 'arrived' AND counted = 1 AND from_place IS NOT NULL"
                    + " GROUP BY from_place, to_place ORDER BY from_place, to_place")) {
                while (rs.next()) {
                    out.add("leg " + rs.getString(1) + "-" + rs.getString(2) + " " + rs.getDouble(3) / 1000.0 + " "
                            + rs.getInt(4));
                }
            }
            try (ResultSet rs = s.executeQuery("SELECT receiver, hour_of_day, AVG(1 - present), COUNT(*) FROM"
                    + " experience_hand_overs GROUP BY receiver, hour_of_day ORDER BY receiver, hour_of_day")) {
                while (rs.next()) {
                    out.add("absent " + rs.getString(1) + " " + rs.getInt(2) + " " + rs.getDouble(3) + " " + rs.getInt(4));
                }
            }
            try (ResultSet rs = s.executeQuery("SELECT receiver, ago, present FROM (SELECT h.receiver, h.present,"
                    + " ROW_NUMBER() OVER (PARTITION BY h.receiver ORDER BY e.shift DESC, h.sim_ms DESC, e.id DESC,"
                    + " h.seq DESC) AS ago FROM experience_hand_overs h JOIN experiences e ON e.id = h.experience_id)"
                    + " WHERE ago <= 10 ORDER BY receiver, ago")) {
                while (rs.next()) {
                    out.add("recent " + rs.getString(1) + " " + rs.getInt(2) + " " + (rs.getInt(3) == 1));
                }
            }
        }
        return out;
    }

    private static List<String> recalled(LongTermMemory m) {
        List<String> out = new ArrayList<>();
        m.legDurations().forEach(l -> out.add("leg " + l.from() + "-" + l.to() + " " + l.meanSeconds() + " " + l.count()));
        m.absenceRates().forEach(a -> out.add("absent " + a.person() + " " + a.hourOfDay() + " " + a.rate() + " "
                + a.count()));
        m.recentHandOvers(MemoryManager.RECENT_HAND_OVERS).forEach(r -> out.add("recent " + r.person() + " " + r.ago()
                + " " + r.present()));
        return out;
    }

    @Test
    void keptTotalsSayWhatEveryExperienceSays(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("memory.db");
        Random rnd = new Random(7);
        try (LongTermMemory m = LongTermMemory.open(file)) {
            for (int i = 0; i < 300; i++) {
                int shift = 1 + i / 40;
                long t0 = rnd.nextInt(3_600_000);
                long t1 = t0 + 1 + rnd.nextInt(90_000);
                String from = rnd.nextInt(10) == 0 ? null : PLACES[rnd.nextInt(PLACES.length)];
                String to = PLACES[rnd.nextInt(PLACES.length)];
                String outcome = rnd.nextInt(5) == 0 ? "blocked" : "arrived";
                List<Experience.HandOver> hands = new ArrayList<>();
                for (int h = rnd.nextInt(3); h > 0; h--) {
                    // sim_ms out of archive order within a shift, as requests end in another order than they began
                    hands.add(new Experience.HandOver(PEOPLE[rnd.nextInt(PEOPLE.length)], rnd.nextBoolean(),
                            rnd.nextInt(3_600_000)));
                }
                String person = PEOPLE[rnd.nextInt(PEOPLE.length)];
                LocalDate day = LocalDate.of(2026, 12, 1 + rnd.nextInt(20));
                // Two experiences of a shift may share a leg (an office visit for two receivers): the second is a copy.
                Experience.Leg leg = new Experience.Leg(from, to, 10, 10, t0, t1, outcome);
                m.archive(new Experience(shift, i + 1, "deliverObject", "n01", person, "completed", null, t0, t1,
                        List.of(leg), hands, List.of(), List.of(), List.of()), day);
                if (rnd.nextInt(8) == 0) {
                    m.archive(new Experience(shift, 1000 + i, "deliverObject", "n01", person, "completed", null, t0,
                            t1, List.of(leg), List.of(), List.of(), List.of(), List.of()), day);
                }
            }
            assertEquals(fromEveryExperience(file), recalled(m), "after archiving");
            m.forgetPerson("p2");
            assertEquals(fromEveryExperience(file), recalled(m), "after forgetting p2");
            m.forgetBefore(LocalDate.of(2026, 12, 10));
            assertEquals(fromEveryExperience(file), recalled(m), "after pruning");
        }
    }
}
