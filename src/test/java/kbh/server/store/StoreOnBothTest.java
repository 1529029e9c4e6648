package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.List;
import kbh.server.store.Store.AuditLine;
import kbh.server.store.Store.AuditRow;
import kbh.server.store.Store.Claim;
import kbh.server.store.Store.EventRow;
import kbh.server.store.Store.FactRow;
import kbh.server.store.Store.Idempotency;
import kbh.server.store.Store.Keyed;
import kbh.server.store.Store.RequestRow;
import org.junit.jupiter.api.AutoClose;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Every public method of the Store, on SQLite in a temporary data folder and on PostgreSQL in a database of a real
 * cluster: the same calls give the same answers. Each test gets a new, empty store.
 */
class StoreOnBothTest {
    @AutoClose
    private static final PostgresCluster pg = new PostgresCluster(); // one cluster a class; a database a test

    /** A new, empty store, and a way to look at its tables beside it (events have no reader in the Store). */
    private record Opened(Store store, String jdbc, String user, String password) implements AutoCloseable {
        Connection raw() throws SQLException {
            return DriverManager.getConnection(jdbc, user, password);
        }

        List<String> column(String sql) throws SQLException {
            List<String> out = new ArrayList<>();
            try (Connection c = raw(); Statement s = c.createStatement(); ResultSet rs = s.executeQuery(sql)) {
                while (rs.next()) {
                    out.add(rs.getString(1));
                }
            }
            return out;
        }

        @Override
        public void close() {
            store.close();
        }
    }

    private static Opened open(String database) throws Exception {
        if (database.equals("sqlite")) {
            Store s = Store.open(Files.createTempDirectory("kbh-both"));
            return new Opened(s, "jdbc:sqlite:" + s.file(), null, null);
        }
        String url = pg.newDatabase();
        Store s = Store.open(url);
        PostgresUrl u = PostgresUrl.parse(url);
        return new Opened(s, u.jdbc(), u.user(), u.password());
    }

    @ParameterizedTest
    @ValueSource(strings = {"sqlite", "postgresql"})
    void usersTheirSecretsAndLogInAttempts(String database) throws Exception {
        try (Opened o = open(database)) {
            Store s = o.store();
            assertTrue(s.addUser("n01", "hash1"));
            assertFalse(s.addUser("n01", "other"), "the id is taken");
            assertEquals("hash1", s.user("n01").secretHash(), "a refused add changes nothing");
            assertTrue(s.addUser("d01", "hash2"));
            assertEquals(List.of("d01", "n01"), s.users().stream().map(Store.UserRow::id).toList());
            assertNull(s.user("nobody"));

            long now = 1_767_225_600_000L; // 2026-01-01: epoch milliseconds outgrow 32 bits
            assertEquals(new Claim(1, 0), s.claimLoginAttempt("n01", now, 3, 60_000));
            assertEquals(new Claim(2, 0), s.claimLoginAttempt("n01", now, 3, 60_000));
            assertEquals(new Claim(3, 0), s.claimLoginAttempt("n01", now, 3, 60_000), "the third locks");
            assertEquals(new Claim(0, now + 60_000), s.claimLoginAttempt("n01", now + 1, 3, 60_000), "locked");
            assertEquals(3, s.user("n01").failedLogins(), "a locked account's attempts are not counted");
            assertEquals(new Claim(1, 0), s.claimLoginAttempt("n01", now + 60_000, 3, 60_000), "the lock ran out");
            assertEquals(new Claim(-1, 0), s.claimLoginAttempt("nobody", now, 3, 60_000));

            s.setFailures("d01", 2, now + 5);
            assertEquals(2, s.user("d01").failedLogins());
            assertEquals(now + 5, s.user("d01").lockedUntil());
            assertTrue(s.setSecret("d01", "hash3"));
            assertEquals(0, s.user("d01").failedLogins(), "a new secret clears the failures");
            assertEquals(0, s.user("d01").lockedUntil());
            assertFalse(s.setSecret("nobody", "x"));
            assertTrue(s.removeUser("d01"));
            assertFalse(s.removeUser("d01"));
            assertEquals(List.of("n01"), s.users().stream().map(Store.UserRow::id).toList());
            assertNull(s.writeFailure());
        }
    }

    private static RequestRow request(long id, Boolean confidential, Boolean urgent) {
        return TestRequests.accepted(id, "deliverObject", "n01", confidential == null ? null : "letter", confidential,
                urgent);
    }

    @ParameterizedTest
    @ValueSource(strings = {"sqlite", "postgresql"})
    void requestsTheirStatesAndTheOutstanding(String database) throws Exception {
        try (Opened o = open(database)) {
            Store s = o.store();
            assertEquals(0, s.maxRequestId());
            s.insertRequest(request(1, true, false), 1, 100);
            s.insertRequest(request(2, null, null), 1, 200);
            long big = 3_000_000_000L; // beyond 32 bits too
            s.insertRequest(request(big, false, true), 1, big);
            assertEquals(request(1, true, false), s.request(1), "the flags come back as they went in");
            assertEquals(request(2, null, null), s.request(2), "and so does their absence");
            assertEquals(request(big, false, true), s.request(big));
            assertNull(s.request(4));
            assertEquals(big, s.maxRequestId());

            s.updateState(1, "in_service", null, 1, 300);
            s.updateState(2, "failed", "the receiver was absent", 2, 50);
            assertEquals("in_service", s.request(1).state());
            assertEquals("the receiver was absent", s.request(2).reason());
            assertEquals(List.of(1L, 2L, big), s.requests().stream().map(RequestRow::id).toList());
            assertEquals(List.of(1L, big), s.outstanding().stream().map(RequestRow::id).toList());
            assertEquals(List.of("accepted", "in_service"), o.column("SELECT state FROM request_states"
                    + " WHERE request_id = 1 ORDER BY seq"), "each change is kept, in order");
            assertEquals(List.of("2:50"), o.column("SELECT run || ':' || sim_ms FROM request_states"
                    + " WHERE request_id = 2 AND state = 'failed'"));
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"sqlite", "postgresql"})
    void idempotencyKeysAndTheAuditLineWrittenWithTheRequest(String database) throws Exception {
        try (Opened o = open(database)) {
            Store s = o.store();
            s.insertRequest(request(1, null, null), 1, 0, new Idempotency("k1", "h1"),
                    new AuditLine("n01", "request", "request 1"));
            s.insertRequest(request(2, null, null), 1, 0, new Idempotency("k2", "h2"), null);
            assertEquals(new Keyed(1, "h1"), s.byIdempotencyKey("n01", "k1"));
            assertEquals(new Keyed(2, "h2"), s.byIdempotencyKey("n01", "k2"));
            assertNull(s.byIdempotencyKey("d01", "k1"), "a key is its user's");
            // The same user's key again: the unique index refuses it, and the transaction writes nothing at all.
            StoreException e = assertThrows(StoreException.class, () -> s.insertRequest(request(3, null, null), 1, 0,
                    new Idempotency("k1", "h3"), new AuditLine("n01", "request", "request 3")));
            assertTrue(e.sentence().startsWith("the server's "), e.sentence());
            assertFalse(e.sentence().contains("SQL"), "a client is not told the database's words: " + e.sentence());
            assertNull(s.request(3));
            assertEquals(List.of("request 1"), s.audit(10).stream().map(AuditRow::detail).toList());
            assertEquals(List.of("accepted", "accepted"), o.column("SELECT state FROM request_states ORDER BY seq"));
            assertTrue(s.writeFailure() != null, "the health check hears of the refused write");
            s.audit("n01", "login", "allowed", null, null);
            assertNull(s.writeFailure(), "a committed write clears it");
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"sqlite", "postgresql"})
    void storedFactsInTheirOrder(String database) throws Exception {
        try (Opened o = open(database)) {
            Store s = o.store();
            String kind = "user_facts:user/5";
            assertFalse(s.hasFacts(kind));
            s.importFacts(kind, List.of(new FactRow(kind, "n01", "user(n01)"), new FactRow(kind, "d01", "user(d01)")));
            assertTrue(s.hasFacts(kind));
            assertEquals(List.of("user(n01)", "user(d01)"), s.facts(kind).stream().map(FactRow::text).toList());
            s.importFacts(kind, List.of(new FactRow(kind, "d01", "user(d01,new)"))); // replaces, at position 0
            // Both are at position 0 now: the order of a tie is the database's, so only the set is compared.
            assertEquals(List.of("user(d01,new)", "user(n01)"), s.facts(kind).stream().map(FactRow::text).sorted()
                    .toList(), "one row per key, the new text");
            assertTrue(s.putFact(kind, "n01", "user(n01,edited)"), "replaced in place");
            assertFalse(s.putFact(kind, "p02", "user(p02)"), "added at the end");
            assertEquals("user(p02)", s.facts(kind).get(2).text());
            assertTrue(s.facts(kind).stream().anyMatch(f -> f.text().equals("user(n01,edited)")));
            assertTrue(s.removeFact(kind, "p02"));
            assertFalse(s.removeFact(kind, "p02"));
            assertEquals(List.of(), s.facts("room_facts:room/2"));
            s.putSetting("imported room_facts:room/2", "2026-12-25");
            assertTrue(s.hasFacts("room_facts:room/2"), "an import of nothing counts as an import");
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"sqlite", "postgresql"})
    void eventsAuditRunsAndSettings(String database) throws Exception {
        try (Opened o = open(database)) {
            Store s = o.store();
            assertEquals(1, s.startRun("hospital", "hospital.world"));
            assertEquals(2, s.startRun("hospital", "hospital.world"));
            s.appendEvent(2, 10, "received", 7, "request 7 received");
            s.appendEvents(2, List.of(new EventRow(20, "plan", 0, "plan"), new EventRow(30, "done", 7, "done")));
            assertEquals(List.of("2|10|received|7|request 7 received", "2|20|plan|-|plan", "2|30|done|7|done"),
                    o.column("SELECT run || '|' || sim_ms || '|' || kind || '|' || COALESCE(CAST(request_id AS TEXT),"
                            + " '-') || '|' || text FROM events ORDER BY seq"), "request 0 is none");

            for (int i = 1; i <= 5; i++) {
                s.audit("n01", "action " + i, i % 2 == 0 ? "refused" : "allowed", i % 2 == 0 ? "rule" : null, null);
            }
            List<AuditRow> last = s.audit(3);
            assertEquals(List.of("action 3", "action 4", "action 5"), last.stream().map(AuditRow::action).toList(),
                    "the last lines, oldest first");
            assertEquals("rule", last.get(1).rule());
            assertNull(last.get(0).rule());
            assertTrue(last.get(0).seq() < last.get(1).seq());

            assertNull(s.setting("x"));
            s.putSetting("x", "1");
            s.putSetting("x", "2");
            assertEquals("2", s.setting("x"));
            s.swapSetting("x", v -> v + "3");
            assertEquals("23", s.setting("x"));
            assertThrows(IllegalStateException.class, () -> s.swapSetting("x", v -> {
                s.putSetting("y", "written inside");
                throw new IllegalStateException("a change that fails");
            }));
            assertEquals("23", s.setting("x"), "a failed swap changes nothing");
            assertNull(s.setting("y"), "not even what it wrote meanwhile");
            s.swapSetting("x", v -> null);
            assertNull(s.setting("x"), "null removes it");
            assertNull(s.writeFailure());
        }
    }
}
