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
 * {@link #MAX_FAILURES} in a row the account is locked for {@link #LOCK_TIME}; an id without an account is
 * locked the same way. A session ends when its account is removed or given a new secret.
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
    private final Strangers strangers = new Strangers();
    /** A session and the secret hash it was opened with: a new secret, or no account, ends it. */
    private record Live(Session session, String secretHash) {
    }

    private final Map<String, Live> sessions = new ConcurrentHashMap<>();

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
        Checked c = check(user, secret);
        if (c.refused() != null) {
            return c.refused();
        }
        String role = roles.apply(user);
        if (role == null) {
            return new Refused(403, "the Policy-Base gives " + user + " no role (rule access_policy:role/2), so "
                    + user + " may not log in");
        }
        Session s = new Session(Secrets.token(), user, role, clock.millis() + sessionTime.toMillis());
        sessions.put(s.token(), new Live(s, c.secretHash()));
        return new Accepted(s);
    }

    /**
     * Checks a logged-in user's current secret (before they set a new one), counted as a log-in attempt is, so
     * that a stolen token cannot be used to guess the secret either.
     *
     * @return null when it is right, else why not (401 wrong, 429 locked)
     */
    public Refused confirm(String user, String secret) {
        return check(user, secret).refused();
    }

    /** A secret checked: refused, or the account's hash. */
    private record Checked(Refused refused, String secretHash) {
    }

    /**
     * The attempt is counted before bcrypt runs, atomically in the store, so that no more than
     * {@link #MAX_FAILURES} wrong secrets in a row are ever checked, however many arrive at once; an id without
     * an account is counted the same way in memory, and gets the same answers.
     */
    private Checked check(String user, String secret) {
        long now = clock.millis();
        Store.Claim claim = user.length() > Strangers.MAX_ID_LENGTH ? new Store.Claim(-1, 0)
                : store.claimLoginAttempt(user, now, MAX_FAILURES, LOCK_TIME.toMillis());
        if (claim.attempt() < 0) {
            claim = strangers.claim(user, now, MAX_FAILURES, LOCK_TIME.toMillis());
        }
        if (claim.attempt() == 0) {
            long minutes = Math.max(1, Duration.ofMillis(claim.lockedUntil() - now).toMinutes() + 1);
            // The same sentence for an unknown id: it names neither the account nor whether it exists.
            return new Checked(new Refused(429, "log-ins for this user id are refused for " + minutes
                    + " minute(s) after " + MAX_FAILURES + " failed ones in a row; the manager can lift the lock by"
                    + " setting a new secret"), null);
        }
        Store.UserRow row = store.user(user);
        if (!Secrets.verify(secret, row == null ? null : row.secretHash())) {
            pause(Math.min(claim.attempt(), MAX_FAILURES) * SLOWDOWN_MS);
            return new Checked(new Refused(401, "wrong user or secret"), null);
        }
        store.setFailures(user, 0, 0);
        return new Checked(null, row.secretHash());
    }

    /**
     * @return the live session of a token, or null when it is unknown or expired, or its account has been removed
     *     or given a new secret since the log-in (also by {@code kbh users} on the command line, which writes the
     *     store while the server runs: so the account is read at every call, by its primary key)
     */
    public Session session(String token) {
        if (token == null) {
            return null;
        }
        Live l = sessions.get(token);
        if (l == null) {
            return null;
        }
        Store.UserRow row = l.session().expiresAtMillis() <= clock.millis() ? null : store.user(l.session().user());
        if (row == null || !row.secretHash().equals(l.secretHash())) {
            sessions.remove(token);
            return null;
        }
        return l.session();
    }

    /** Ends a session. */
    public void logout(String token) {
        sessions.remove(token);
    }

    /** Ends every session of a user (removed, or given a new secret). */
    public void endSessionsOf(String user) {
        sessions.values().removeIf(l -> l.session().user().equals(user));
    }

    private static void pause(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
