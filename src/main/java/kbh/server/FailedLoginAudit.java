package kbh.server;

import java.time.Clock;
import java.time.Instant;
import kbh.server.store.Store;

/**
 * The audit of refused log-ins, which anyone can cause without an account: each line is short (an id that cannot
 * be an account's is not stored, only its length), and at most {@link #LINES_PER_MINUTE} lines are written a
 * minute; the rest are counted, and the first line of a later minute says how many there were. So strangers
 * cannot fill the disk through the audit log, and the manager still sees that an attack happened.
 */
final class FailedLoginAudit {
    /** Refused log-ins written one by one in a minute; a shift's real typing errors stay well below. */
    static final int LINES_PER_MINUTE = 30;
    private static final long MINUTE_MS = 60_000;

    private final Store store;
    private final Clock clock;
    private long windowStart = Long.MIN_VALUE;
    private int written;
    private int skipped;

    FailedLoginAudit(Store store, Clock clock) {
        this.store = store;
        this.clock = clock;
    }

    /** Records a refused log-in of an id, with the sentence it was answered; or only counts it. */
    synchronized void refused(String user, String sentence) {
        long now = clock.millis();
        if (now - windowStart >= MINUTE_MS) {
            if (skipped > 0) {
                store.audit(null, "login", "refused", null, skipped + " more refused log-in(s) in the minute from "
                        + Instant.ofEpochMilli(windowStart) + " were only counted (at most " + LINES_PER_MINUTE
                        + " a minute are written one by one)");
            }
            windowStart = now;
            written = 0;
            skipped = 0;
        }
        if (written >= LINES_PER_MINUTE) {
            skipped++;
            return;
        }
        written++;
        boolean anId = UserAdmin.idProblem(user) == null;
        store.audit(anId ? user : null, "login", "refused", null, anId ? sentence
                : sentence + " (a user id of " + user.length() + " characters, which no account has; not stored)");
    }
}
