package kbh.server.auth;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneOffset;
import kbh.server.store.Store;
import org.junit.jupiter.api.Test;

/** Log-ins on a real SQLite folder with a clock the test moves: tokens expire, failures lock, hashes are bcrypt. */
class AccountsTest {
    /** A clock the test moves forward. */
    private static final class MovingClock extends Clock {
        Instant now = Instant.parse("2026-12-15T08:00:00Z");

        @Override
        public Instant instant() {
            return now;
        }

        @Override
        public ZoneOffset getZone() {
            return ZoneOffset.UTC;
        }

        @Override
        public Clock withZone(java.time.ZoneId zone) {
            return this;
        }
    }

    @Test
    void aTokenExpiresAndFailedLogInsLockForAWhile() throws Exception {
        Path dir = Files.createTempDirectory("kbh-accounts");
        MovingClock clock = new MovingClock();
        try (Store store = Store.open(dir)) {
            store.addUser("n01", Secrets.hash("nurse-secret-1"));
            String hash = store.user("n01").secretHash();
            assertTrue(hash.startsWith("$2a$10$"), "not a bcrypt hash: " + hash);
            assertFalse(hash.contains("nurse-secret-1"));
            Accounts accounts = new Accounts(store, u -> u.equals("n01") ? "nurse" : null, Duration.ofMinutes(30),
                    clock);
            Accounts.Session s = ((Accounts.Accepted) accounts.login("n01", "nurse-secret-1")).session();
            assertEquals("nurse", s.role());
            assertNotNull(accounts.session(s.token()));
            clock.now = clock.now.plus(Duration.ofMinutes(29));
            assertNotNull(accounts.session(s.token()), "expired too early");
            clock.now = clock.now.plus(Duration.ofMinutes(2));
            assertNull(accounts.session(s.token()), "a token outlived its session");

            for (int i = 0; i < Accounts.MAX_FAILURES; i++) {
                assertEquals(401, ((Accounts.Refused) accounts.login("n01", "wrong-" + i)).status());
            }
            Accounts.Login locked = accounts.login("n01", "nurse-secret-1");
            assertEquals(429, ((Accounts.Refused) locked).status(), "the right secret works on a locked account");
            clock.now = clock.now.plus(Accounts.LOCK_TIME).plusSeconds(1);
            assertTrue(accounts.login("n01", "nurse-secret-1") instanceof Accounts.Accepted, "the lock never ends");
        }
    }

    @Test
    void aUserThePolicyBaseDoesNotKnowMayNotLogInAndTokensDiffer() throws Exception {
        try (Store store = Store.open(Files.createTempDirectory("kbh-accounts"))) {
            store.addUser("ghost", Secrets.hash("ghost-secret"));
            store.addUser("n01", Secrets.hash("nurse-secret-1"));
            Accounts accounts = new Accounts(store, u -> u.equals("n01") ? "nurse" : null, Duration.ofMinutes(5),
                    Clock.systemUTC());
            assertEquals(403, ((Accounts.Refused) accounts.login("ghost", "ghost-secret")).status());
            String a = ((Accounts.Accepted) accounts.login("n01", "nurse-secret-1")).session().token();
            String b = ((Accounts.Accepted) accounts.login("n01", "nurse-secret-1")).session().token();
            assertNotEquals(a, b);
            accounts.endSessionsOf("n01");
            assertNull(accounts.session(a));
            assertNull(accounts.session(b));
        }
    }

    @Test
    void weakSecretsAreRefused() {
        assertNotNull(Secrets.weakness("short"));
        assertNotNull(Secrets.weakness("x".repeat(73)));
        assertNotNull(Secrets.weakness("tab\tinside"));
        assertNull(Secrets.weakness("long-enough"));
    }
}
