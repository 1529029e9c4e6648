package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.Statement;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import kbh.memory.LongTermMemory;
import kbh.memory.Migrations;
import org.flywaydb.core.Flyway;
import org.junit.jupiter.api.Test;

/**
 * The migrations serve PostgreSQL through placeholders, and a data folder made before that still opens: its
 * migrations as they were on main (copied, byte for byte, into {@code migrations-before-postgresql}) make a folder,
 * rows go in, and today's Store and Long-Term Memory open it and find them.
 */
class MigrationsBeforePostgresqlTest {
    private static final String BEFORE = "kbh/server/store/migrations-before-postgresql";
    private static final String[] FILES = {"V1__journal.sql", "V2__stored_facts.sql", "V3__memory.sql",
        "V4__idempotency_key.sql", "V5__memory_totals.sql"};

    private static String resource(String path) throws Exception {
        try (InputStream in = MigrationsBeforePostgresqlTest.class.getResourceAsStream(path)) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    @Test
    void sqliteRunsTheVeryTextOfTheMigrationsBeforePostgresql() throws Exception {
        for (String f : FILES) {
            String now = resource("/db/migration/" + f);
            String before = resource("/" + BEFORE + "/" + f);
            assertEquals(before, Migrations.sqliteText("/db/migration/" + f), f);
            if (f.startsWith("V2") || f.startsWith("V4")) {
                assertEquals(before, now, f + " needed no placeholder, so its checksum is unchanged");
            } else {
                assertNotEquals(before, now, f + " has placeholders for PostgreSQL");
            }
        }
    }

    /** A data folder as KBH made it before PostgreSQL, with a row in the tables a start reads. */
    private static Path folderBeforePostgresql() throws Exception {
        Path data = Files.createTempDirectory("kbh-before-pg");
        String url = "jdbc:sqlite:" + data.resolve(Store.FILE);
        Flyway.configure().dataSource(url, null, null).locations("classpath:" + BEFORE).load().migrate();
        try (Connection c = DriverManager.getConnection(url); Statement s = c.createStatement()) {
            s.execute("INSERT INTO users(id, secret_hash, created_at) VALUES ('manager', 'hash', '2026-12-01')");
            s.execute("INSERT INTO requests(id, service, requested_by, requested_for, from_place, to_place, state,"
                    + " accepted_at, updated_at) VALUES (7, 'deliverMedicine', 'n01', 'p02', 'nursesRoom',"
                    + " 'femaleWard', 'scheduled', 't', 't')");
            s.execute("INSERT INTO request_states(request_id, state, run, sim_ms, at)"
                    + " VALUES (7, 'accepted', 1, 10, 't')");
            s.execute("INSERT INTO facts VALUES ('user_facts:user/5', 'n01', 'user(n01,nurse,a,b,c)', 0)");
            s.execute("INSERT INTO settings VALUES ('known users', 'n01')");
            s.execute("INSERT INTO runs(started_at, setting, world) VALUES ('t', 'hospital', 'hospital.world')");
            s.execute("INSERT INTO experiences(shift, request_id, service, requested_by, requested_for, outcome,"
                    + " sim_start_ms, sim_end_ms, stored_on) VALUES (1, 7, 'deliverMedicine', 'n01', 'p02',"
                    + " 'completed', 0, 9000, '2026-12-01')");
            s.execute("INSERT INTO experience_legs VALUES (1, 0, 'nursesRoom', 'femaleWard', 12.5, 13.0, 0, 9000,"
                    + " 'arrived', 1)");
            s.execute("INSERT INTO leg_totals VALUES ('nursesRoom', 'femaleWard', 9000, 1)");
        }
        return data;
    }

    private static Map<String, Integer> sums(Path data) throws Exception {
        Map<String, Integer> sums = new HashMap<>();
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve(Store.FILE));
                Statement s = c.createStatement();
                ResultSet rs = s.executeQuery("SELECT version, checksum FROM flyway_schema_history")) {
            while (rs.next()) {
                sums.put(rs.getString(1), rs.getInt(2));
            }
        }
        return sums;
    }

    @Test
    void aDataFolderMadeBeforePostgresqlOpensWithItsRows() throws Exception {
        Path data = folderBeforePostgresql();
        Map<String, Integer> before = sums(data);
        assertEquals(5, before.size());
        for (int open = 0; open < 2; open++) { // the second open finds the sums adopted by the first
            try (Store store = Store.open(data)) {
                assertEquals("hash", store.user("manager").secretHash());
                Store.RequestRow r = store.request(7);
                assertEquals("scheduled", r.state());
                assertEquals("femaleWard", r.to());
                assertEquals(List.of(r), store.outstanding());
                assertEquals(7, store.maxRequestId());
                assertEquals("user(n01,nurse,a,b,c)", store.facts("user_facts:user/5").get(0).text());
                assertEquals("n01", store.setting(Store.KNOWN_USERS));
                assertEquals(2 + open, store.startRun("hospital", "hospital.world"), "runs go on from the folder's");
            }
        }
        Map<String, Integer> after = sums(data);
        assertEquals(10, after.size(), "V6 to V10 applied");
        assertEquals(before.get("2"), after.get("2"));
        assertEquals(before.get("4"), after.get("4"));
        for (String v : new String[] {"1", "3", "5"}) {
            assertNotEquals(before.get(v), after.get(v), "V" + v + "'s sum is today's file's");
        }
        try (LongTermMemory memory = LongTermMemory.open(data.resolve(Store.FILE))) {
            assertEquals(1, memory.experiences().size());
            assertEquals(9.0, memory.legDuration("nursesRoom", "femaleWard").meanSeconds(), 1e-9);
            assertEquals(2, memory.nextShift());
        }
    }

    @Test
    void aMemoryFileMadeBeforePostgresqlOpensToo() throws Exception {
        Path file = folderBeforePostgresql().resolve(Store.FILE); // a --memory FILE has the same migrations
        try (LongTermMemory memory = LongTermMemory.open(file)) {
            assertEquals("completed", memory.experiences().get(0).experience().outcome());
        }
    }

    @Test
    void aHistoryWithAnyOtherSumIsStillRefused() throws Exception {
        Path data = folderBeforePostgresql();
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve(Store.FILE));
                Statement s = c.createStatement()) {
            s.execute("UPDATE flyway_schema_history SET checksum = checksum + 1 WHERE version = '3'"); // edited by hand
        }
        StoreException e = assertThrows(StoreException.class, () -> Store.open(data));
        assertTrue(e.getMessage().startsWith("cannot bring the database " + data.resolve(Store.FILE).toAbsolutePath()
                + " up to date: Validate failed"), e.getMessage());
    }
}
