package kbh.server.auth;

import java.time.Clock;
import java.time.Duration;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Function;
import kbh.server.store.Store;

/**
 * Log-ins: a user's secret is checked against its bcrypt hash, and a good one
 * gets a session token that expires. Failed log-ins are slowed down, and after
 * {@link #MAX_FAILURES} in a row the account is locked for {@link #LOCK_TIME}.
 * The role comes from the Policy-Base at each log-in, never from the database.
 */
public final class Accounts {
    /** Failed log-ins in a row before the account is locked. */
    public static final int MAX_FAILURES = 5;
    /** How long a locked account stays locked. */
    public static final Duration LOCK_TIME = Duration.ofMinutes(5);
    /** Extra wait per failed log-in in a row, so that guessing is slow even before the lock. */
    static final long SLOWDOWN_MS = 200;

    /** A logged-in user. */
    public record Session(String token, String user, String role, long expiresAtMillis) {
    }

    /** What a log-in came to. */
    public sealed interface Login permits Accepted, Refused {
    }

    /** A good log-in. */
    public record Accepted(Session session) implements Login {
    }

    /**
     * A refused log-in.
     *
     * @param status 401 (wrong user or secret), 403 (no role in the Policy-Base) or 429 (locked)
     */
    public record Refused(int status, String message) implements Login {
    }

    private final Store store;
    private final Function<String, String> roles;
    private final Duration sessionTime;
    private final Clock clock;
    private final Map<String, Session> sessions = new ConcurrentHashMap<>();

    /**
     * @param roles a user's role from the Policy-Base, or null for a user it does not know
     * @param sessionTime how long a token is good for
     */
    public Accounts(Store store, Function<String, String> roles, Duration sessionTime, Clock clock) {
        this.store = store;
        this.roles = roles;
        this.sessionTime = sessionTime;
        this.clock = clock;
    }

    /** Checks a user's secret and opens a session. */
    public Login login(String user, String secret) {
        Store.UserRow row = store.user(user);
        long now = clock.millis();
        if (row != null && row.lockedUntil() > now) {
            long minutes = Math.max(1, Duration.ofMillis(row.lockedUntil() - now).toMinutes() + 1);
            return new Refused(429, user + " is locked after " + MAX_FAILURES + " failed log-ins; try again in "
                    + minutes + " minute(s), or ask the manager to set a new secret");
        }
        if (!Secrets.verify(secret, row == null ? null : row.secretHash())) {
            if (row != null) {
                int failed = row.failedLogins() + 1;
                boolean lock = failed >= MAX_FAILURES;
                store.setFailures(user, lock ? 0 : failed, lock ? now + LOCK_TIME.toMillis() : 0);
                pause(Math.min(failed, MAX_FAILURES) * SLOWDOWN_MS);
            } else {
                pause(SLOWDOWN_MS);
            }
            return new Refused(401, "wrong user or secret");
        }
        if (row.failedLogins() > 0) {
            store.setFailures(user, 0, 0);
        }
        String role = roles.apply(user);
        if (role == null) {
            return new Refused(403, "the Policy-Base gives " + user + " no role (rule access_policy:role/2), so "
                    + user + " may not log in");
        }
        Session s = new Session(Secrets.token(), user, role, now + sessionTime.toMillis());
        sessions.put(s.token(), s);
        return new Accepted(s);
    }

    /** @return the live session of a token, or null when it is unknown or expired */
    public Session session(String token) {
        if (token == null) {
            return null;
        }
        Session s = sessions.get(token);
        if (s != null && s.expiresAtMillis() <= clock.millis()) {
            sessions.remove(token);
            return null;
        }
        return s;
    }

    /** Ends a session. */
    public void logout(String token) {
        sessions.remove(token);
    }

    /** Ends every session of a user (removed, or given a new secret). */
    public void endSessionsOf(String user) {
        sessions.values().removeIf(s -> s.user().equals(user));
    }

    private static void pause(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
