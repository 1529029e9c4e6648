package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import kbh.memory.Experience;
import kbh.memory.LongTermMemory;
import org.junit.jupiter.api.AutoClose;
import org.junit.jupiter.api.Test;

/**
 * The Long-Term Memory on PostgreSQL answers as on SQLite: the same experiences archived in a data folder's database
 * and in a PostgreSQL store's, then the same questions and erasures; SQLite's answers are the reference.
 */
class MemoryOnBothTest {
    @AutoClose
    private static final PostgresCluster pg = new PostgresCluster();
    private static final String[] PLACES = {"nursesRoom", "femaleWard", "maleWard", "vipCabin"};
    private static final String[] PEOPLE = {"p01", "p010", "p02", "n01"};
    private static final LocalDate DAY = LocalDate.of(2026, 12, 1);

    /** What the memory and the journal beside it said, step by step, as lines to compare. */
    private static List<String> workload(LongTermMemory m, Store journal) {
        List<String> said = new ArrayList<>();
        Random rnd = new Random(25);
        journal.insertRequest(TestRequests.accepted(1, "provideInfo", "p01", null, null, null), 1, 0);
        journal.insertRequest(TestRequests.accepted(2, "provideInfo", "p010", null, null, null), 1, 0);
        journal.appendEvent(1, 5, "note", 0, "p01 was absent");
        journal.appendEvent(1, 6, "note", 0, "p010 was absent");
        for (int i = 0; i < 80; i++) {
            int shift = 1 + i / 20;
            long t0 = rnd.nextInt(7_200_000);
            List<Experience.Leg> legs = new ArrayList<>();
            for (int l = rnd.nextInt(3); l >= 0; l--) {
                long s = i % 7 == 0 ? 1000 : t0 + l * 60_000L; // every 7th shares a leg of its shift with the others
                legs.add(new Experience.Leg(rnd.nextInt(8) == 0 ? null : PLACES[rnd.nextInt(PLACES.length)],
                        PLACES[rnd.nextInt(PLACES.length)], rnd.nextInt(6) == 0 ? Double.NaN : 10 + rnd.nextDouble(),
                        11 + rnd.nextDouble(), s, s + 1 + rnd.nextInt(90_000), rnd.nextInt(5) == 0 ? "blocked"
                                : "arrived"));
            }
            List<Experience.HandOver> hands = new ArrayList<>();
            for (int h = rnd.nextInt(4); h > 0; h--) {
                hands.add(new Experience.HandOver(PEOPLE[rnd.nextInt(PEOPLE.length)], rnd.nextBoolean(),
                        rnd.nextInt(86_400_000)));
            }
            String by = PEOPLE[rnd.nextInt(PEOPLE.length)];
            List<Experience.Note> notes = List.of(new Experience.Note(t0 + 2, "second stored, earlier"),
                    new Experience.Note(t0 + 1, "blocked by " + PEOPLE[rnd.nextInt(PEOPLE.length)]));
            m.archive(new Experience(shift, i + 1, "deliverMedicine", by, "p02", "completed",
                    i % 9 == 0 ? "asked by " + by : null, t0, t0 + 100_000, legs, hands, notes,
                    i % 5 == 0 ? List.of(new Experience.Note(t0 + 3, by)) : List.of(), notes), DAY.plusDays(i / 10));
        }
        said.addAll(answers(m));
        said.add("forget p01: " + m.forgetPerson("p01"));
        said.add("journal after: " + journal.requests().stream().map(r -> r.requestedBy()).toList());
        said.addAll(answers(m));
        said.add("forget before: " + m.forgetBefore(DAY.plusDays(3)));
        said.add("prune: " + m.prune(2, DAY.plusDays(7)));
        said.addAll(answers(m));
        return said;
    }

    private static List<String> answers(LongTermMemory m) {
        List<String> out = new ArrayList<>();
        out.add("next shift " + m.nextShift());
        m.legDurations().forEach(l -> out.add(String.format(Locale.ROOT, "leg %s-%s %.9f %d", l.from(), l.to(),
                l.meanSeconds(), l.count())));
        m.absenceRates().forEach(a -> out.add(String.format(Locale.ROOT, "absent %s %d %.9f %d", a.person(),
                a.hourOfDay(), a.rate(), a.count())));
        m.recentHandOvers(10).forEach(r -> out.add("recent " + r.person() + " " + r.ago() + " " + r.present()));
        m.recentHandOvers(20).forEach(r -> out.add("recent of 20 " + r.person() + " " + r.ago() + " " + r.present()));
        m.experiences().forEach(e -> out.add("stored " + e.storedOn() + " " + e.experience()));
        return out;
    }

    @Test
    void postgresqlsMentionsNamesAPersonAsAWordAsPersonMentionsDoes() throws Exception {
        String url = pg.newDatabase();
        Store.open(url).close(); // migrated
        String db = url.substring(url.lastIndexOf('/') + 1);
        String[][] cases = {{"p01 was absent", "p01", "1"}, {"p010 was absent", "p01", "0"}, {"(p01)", "p01", "1"},
            {"axb", "a.b", "0"}, {"see a.b now", "a.b", "1"}, {"p01ü", "p01", "0"}, {"_p01", "p01", "0"},
            {"n01,p01", "p01", "1"}, {"anything", "", "0"}, {"[x]+", "[x]+", "1"}, {"a\\b", "a\\b", "1"}};
        try (java.sql.Connection c = pg.connect(db)) {
            for (String[] k : cases) {
                try (java.sql.PreparedStatement ps = c.prepareStatement("SELECT mentions(?, ?), mentions(NULL, ?)")) {
                    ps.setString(1, k[0]);
                    ps.setString(2, k[1]);
                    ps.setString(3, k[1]);
                    try (java.sql.ResultSet rs = ps.executeQuery()) {
                        rs.next();
                        assertEquals(k[2], rs.getString(1), k[0] + " names " + k[1]);
                        assertEquals("0", rs.getString(2), "no text names nobody");
                    }
                }
            }
        }
    }

    @Test
    void theMemoryOnPostgresqlAnswersAsOnSqlite() throws Exception {
        Path data = Files.createTempDirectory("kbh-memory-both");
        List<String> sqlite;
        try (Store journal = Store.open(data); LongTermMemory m = LongTermMemory.open(data.resolve(Store.FILE))) {
            sqlite = workload(m, journal);
        }
        String url = pg.newDatabase();
        PostgresUrl u = PostgresUrl.parse(url);
        List<String> postgresql;
        try (Store journal = Store.open(url);
                LongTermMemory m = LongTermMemory.onPostgresql(u.jdbc(), u.user(), u.password(), u.toString())) {
            assertEquals(u.toString(), m.where());
            postgresql = workload(m, journal);
        }
        assertTrue(sqlite.contains("journal after: [p010]"), "forgetting p01 keeps p010's: " + sqlite);
        assertTrue(sqlite.stream().anyMatch(l -> l.startsWith("stored ") && l.contains("planned") && l.contains("NaN")),
                "a leg without a planned path is in the workload");
        assertTrue(sqlite.stream().anyMatch(l -> l.matches("forget p01: [1-9][0-9]*")), "p01 had experiences");
        assertTrue(sqlite.stream().anyMatch(l -> l.matches("forget before: [1-9][0-9]*")), "so had the first days");
        assertTrue(sqlite.stream().anyMatch(l -> l.startsWith("recent of 20 ") && l.contains(" 15 ")),
                "more hand-overs of a person than are kept for recall");
        assertEquals(sqlite.size(), postgresql.size());
        for (int i = 0; i < sqlite.size(); i++) {
            assertEquals(sqlite.get(i), postgresql.get(i), "line " + i);
        }
    }
}
