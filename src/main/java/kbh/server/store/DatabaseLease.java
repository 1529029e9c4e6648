package kbh.server.store;

import java.time.Clock;
import java.time.Duration;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The database's own refusal of a second server: the server that serves a data folder holds a lease row in its
 * database, naming the token of its {@link FolderLock} and renewed every few seconds. A second server whose lock
 * file was deleted under the first (the OS then lets both lock "kbh.lock") finds a fresh lease that names another
 * lock file's token, and stops. After a crash the new server holds the very lock file the lease names, so it takes
 * the lease at once: a restart after SIGKILL is never kept waiting.
 *
 * <p>Why not an exclusive SQLite lock: {@code kbh users} and the Long-Term Memory write to the same database while
 * the server runs (docs/server.md), and {@code PRAGMA locking_mode=EXCLUSIVE} would shut them out too.
 */
public final class DatabaseLease implements AutoCloseable {
    /** The setting that holds the lease. */
    static final String KEY = "server lease";
    /** How often the holder renews it. */
    static final Duration RENEW = Duration.ofSeconds(5);
    /** A lease not renewed for this long belongs to a server that is gone. */
    static final Duration STALE = Duration.ofSeconds(20);
    private static final Logger LOG = LoggerFactory.getLogger(DatabaseLease.class);

    private final Store store;
    private final String token;
    private final Clock clock;
    private final ScheduledExecutorService renewer;

    private DatabaseLease(Store store, String token, Clock clock, boolean renew) {
        this.store = store;
        this.token = token;
        this.clock = clock;
        this.renewer = renew ? Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "database-lease");
            t.setDaemon(true);
            return t;
        }) : null;
        if (renewer != null) {
            renewer.scheduleAtFixedRate(this::renew, RENEW.toMillis(), RENEW.toMillis(), TimeUnit.MILLISECONDS);
        }
    }

    /**
     * Takes the lease for the server holding this folder lock, renewed on a timer until closed.
     *
     * @throws StoreException naming the other server when it holds a fresh lease on another lock file
     */
    public static DatabaseLease claim(Store store, FolderLock lock) {
        return claim(store, lock, Clock.systemUTC(), true);
    }

    /** @param renew false for a test that renews by hand ({@link #renew}) */
    static DatabaseLease claim(Store store, FolderLock lock, Clock clock, boolean renew) {
        long now = clock.millis();
        String mine = lock.token() + " " + ProcessHandle.current().pid() + " " + now;
        store.swapSetting(KEY, held -> {
            if (held != null) {
                String[] h = held.split(" ");
                long age = now - Long.parseLong(h[2]);
                boolean sameLock = h[0].equals(lock.previousToken()); // its holder locked the file this one locks now
                if (!sameLock && age < STALE.toMillis()) {
                    throw new StoreException("another kbh serve (process " + h[1] + ") serves the database "
                            + store.where() + " and renewed its hold " + Math.max(0, age / 1000) + " s ago, though"
                            + " kbh.lock was deleted under it; stop that server (or wait " + STALE.toSeconds()
                            + " s if it is gone), or give this one another --data DIR");
                }
            }
            return mine;
        });
        return new DatabaseLease(store, lock.token(), clock, renew);
    }

    /** Renews the lease; a write that fails (a full disk) is tried again at the next turn. */
    void renew() {
        try {
            store.swapSetting(KEY, held -> held != null && held.startsWith(token + " ")
                    ? token + " " + ProcessHandle.current().pid() + " " + clock.millis() : held);
        } catch (StoreException e) {
            LOG.warn("the server's hold on its database could not be renewed: {}", e.getMessage());
        }
    }

    @Override
    public void close() {
        if (renewer != null) {
            renewer.shutdownNow();
        }
        try {
            store.swapSetting(KEY, held -> held != null && held.startsWith(token + " ") ? null : held);
        } catch (StoreException e) {
            // the next server finds our lock file's token in it and takes it over
        }
    }
}
