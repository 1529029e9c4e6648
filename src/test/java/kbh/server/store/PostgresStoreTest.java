package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AutoClose;
import org.junit.jupiter.api.Test;

/** What only a PostgreSQL store does: say why it cannot be used, be shared by several stores, outlive a restart. */
class PostgresStoreTest {
    @AutoClose
    private static final PostgresCluster pg = new PostgresCluster(); // one cluster a class; a database a test

    private static String refusal(String url) {
        StoreException e = assertThrows(StoreException.class, () -> Store.open(url));
        assertFalse(e.getMessage().contains(pg.password()), "the password is never shown: " + e.getMessage());
        assertFalse(e.getMessage().contains("Exception"), "no Java words: " + e.getMessage());
        return e.getMessage();
    }

    @Test
    void aStoreThatCannotBeUsedSaysWhereAndWhy() throws Exception {
        int closed;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            closed = s.getLocalPort();
        }
        String pw = pg.password();
        assertEquals("cannot use the PostgreSQL store postgresql://kbh@127.0.0.1:" + closed + "/kbh: the server at"
                + " 127.0.0.1:" + closed + " refused the connection (is PostgreSQL running there, listening on that"
                + " port?)", refusal("postgresql://kbh:" + pw + "@127.0.0.1:" + closed + "/kbh"));
        assertEquals("cannot use the PostgreSQL store postgresql://kbh@127.0.0.1:" + pg.port() + "/kbh: the server at"
                + " 127.0.0.1:" + pg.port() + " refused the password of the user kbh",
                refusal("postgresql://kbh:not-" + pw + "@127.0.0.1:" + pg.port() + "/kbh"));
        assertTrue(refusal("postgresql://kbh:" + pw + "@127.0.0.1:" + pg.port() + "/nope").endsWith(
                " has no database nope (make it: createdb -O kbh nope)"));
        assertTrue(refusal("postgresql://kbh@127.0.0.1:" + pg.port() + "/kbh").endsWith(
                " asks for a password and the URL gives none"));
        assertEquals("the store postgresql://kbh:***@127.0.0.1:5432 is not a PostgreSQL URL: it names no database"
                + " after the host (…@HOST:PORT/DATABASE); write it as postgresql://USER:PASSWORD@HOST:PORT/DATABASE",
                refusal("postgresql://kbh:" + pw + "@127.0.0.1:5432"));
        assertEquals("cannot use the PostgreSQL store postgresql://kbh@no-such-host.invalid:5432/kbh: no host of that"
                + " name is known", refusal("postgresql://kbh:" + pw + "@no-such-host.invalid/kbh"));
        try (ServerSocket web = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) { // not PostgreSQL
            Thread answer = new Thread(() -> {
                try (java.net.Socket c = web.accept()) {
                    c.getOutputStream().write("HTTP/1.1 400 Bad Request\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
                } catch (java.io.IOException e) {
                    // the test says what the store made of it
                }
            });
            answer.start();
            assertTrue(refusal("postgresql://kbh:" + pw + "@127.0.0.1:" + web.getLocalPort() + "/kbh").endsWith(
                    " answered, but not as a PostgreSQL server does (is that its port?)"));
            answer.join(5_000);
        }
        assertTrue(refusal("mysql://kbh:" + pw + "@127.0.0.1/kbh").contains("it does not begin with postgresql://"));
        assertTrue(refusal("postgresql://127.0.0.1/kbh").contains("it names no user"));
    }

    @Test
    void theJdbcFormAndAnEncodedPasswordOpenToo() throws Exception {
        String url = pg.newDatabase();
        try (Store s = Store.open("jdbc:" + url)) {
            assertTrue(s.addUser("n01", "h"));
            assertEquals(url.replace(":" + pg.password() + "@", "@"), s.where(), "where() names no password");
            assertEquals(null, s.file());
        }
        PostgresUrl u = PostgresUrl.parse("postgresql://a%40b:p%2Fw+x@[::1]/db%20one?sslmode=disable");
        assertEquals("a@b", u.user());
        assertEquals("p/w+x", u.password());
        assertEquals("db one", u.database());
        assertEquals("jdbc:postgresql://[::1]:5432/db one?sslmode=disable&connectTimeout=5", u.jdbc());
    }

    @Test
    void storesSharingADatabaseNeitherLoseASwapNorShareARunNumberNorAFactsPlace() throws Exception {
        String url = pg.newDatabase();
        int stores = 4;
        int swaps = 25;
        List<Store> open = new ArrayList<>();
        ExecutorService pool = Executors.newFixedThreadPool(stores);
        try {
            for (int i = 0; i < stores; i++) {
                open.add(Store.open(url)); // each its own connection, as each process has
            }
            List<Future<List<Integer>>> runs = new ArrayList<>();
            for (Store s : open) {
                runs.add(pool.submit((Callable<List<Integer>>) () -> {
                    List<Integer> mine = new ArrayList<>();
                    for (int k = 0; k < swaps; k++) {
                        s.swapSetting("counter", v -> String.valueOf(v == null ? 1 : Integer.parseInt(v) + 1));
                        mine.add(s.startRun("hospital", "hospital.world"));
                        s.addUser("u" + k, "h"); // the same ids from every store at once: one add wins each
                        s.putFact("user_facts:user/5", "u" + k, "user(u" + k + ")"); // and one insert, the rest replace
                    }
                    return mine;
                }));
            }
            Set<Integer> numbers = new HashSet<>();
            for (Future<List<Integer>> f : runs) {
                numbers.addAll(f.get());
            }
            assertEquals(String.valueOf(stores * swaps), open.get(0).setting("counter"), "no swap was lost");
            assertEquals(stores * swaps, numbers.size(), "every start has its own run number");
            assertEquals(swaps, open.get(0).users().size());
            Store first = open.get(0);
            assertEquals(swaps, first.facts("user_facts:user/5").size(), "one fact a key");
            synchronized (first) {
                assertEquals(List.of((long) swaps), first.query("SELECT COUNT(DISTINCT position) FROM facts",
                        rs -> rs.getLong(1)), "each at a place of its own");
            }
        } finally {
            pool.shutdownNow();
            open.forEach(Store::close);
        }
    }

    @Test
    void aStoreOutlivesARestartOfTheServer() throws Exception {
        try (Store s = Store.open(pg.newDatabase())) {
            s.putSetting("x", "before");
            pg.restart();
            StoreException cut = null;
            for (int i = 0; i < 2 && cut == null; i++) {
                try {
                    assertEquals("before", s.setting("x"));
                } catch (StoreException e) {
                    cut = e; // the call that finds the connection cut fails; the next opens another
                }
            }
            if (cut != null) {
                assertEquals("the server's database could not be read (the database server cannot be reached)",
                        cut.sentence());
            }
            assertEquals("before", s.setting("x"));
            s.putSetting("x", "after");
            assertEquals("after", s.setting("x"));
            assertEquals(null, s.writeFailure());
        }
    }
}
