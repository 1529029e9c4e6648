package kbh.server.store;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import kbh.memory.Migrations;
import org.flywaydb.core.api.FlywayException;

/**
 * The server's journal: the data folder's SQLite file, or a PostgreSQL database that many processes share
 * (docs/postgresql.md). Its schema is brought up to date by Flyway's migrations ({@code db/migration}, the same
 * files for both), so that an older folder opens in a newer KBH. One connection, every method synchronized: SQLite
 * writes one transaction at a time anyway, and each write is committed when the method returns (a request is on
 * disk before its 201 is sent).
 */
public final class Store implements AutoCloseable {
    /** The database file inside the data folder. */
    public static final String FILE = "kbh.sqlite";
    /** The namespace of the store's advisory locks on PostgreSQL ("kbh"), apart from Flyway's and others'. */
    private static final int LOCKS = 0x6b6268;

    private final Path file;
    /** The file, or the PostgreSQL URL without its password: what messages name. */
    private final String where;
    /** Where a PostgreSQL store is; null for SQLite. */
    private final PostgresUrl postgres;
    private Connection db;
    /** On PostgreSQL, set when a failure lost the connection (a restarted server): the next call opens another. */
    private boolean lost;
    /** True while {@link #inTransaction} runs: a lost connection is not replaced in the middle of one. */
    private boolean transaction;
    /** Why the last write failed, until a write is committed again (read by the health check on other threads). */
    private volatile String writeFailure;

    private Store(Path file, String where, PostgresUrl postgres, Connection db) {
        this.file = file;
        this.where = where;
        this.postgres = postgres;
        this.db = db;
    }

    /** The setting that lists, comma-separated, the ids the running server's access policy gives a role. */
    public static final String KNOWN_USERS = "known users";

    /**
     * Opens (creating it when new) the data folder's database and migrates its schema.
     *
     * @throws StoreException naming the folder when it cannot be made, read or migrated
     */
    public static Store open(Path dataDir) {
        Path file = dataDir.resolve(FILE).toAbsolutePath();
        boolean made;
        try {
            DataFolder.make(dataDir);
            refuseEmpty(file);
            made = !Files.exists(file);
            DataFolder.makeOwnerOnly(file); // before SQLite opens it: its -wal and -shm take this file's mode
            DataFolder.narrowDatabase(file);
        } catch (IOException e) {
            throw new StoreException("cannot make the data folder " + dataDir + " (" + kbh.util.TextFiles.why(e) + ")");
        }
        String url = "jdbc:sqlite:" + file;
        try {
            Migrations.migrate(url, null, null, Migrations.Dialect.SQLITE);
        } catch (FlywayException | SQLException e) {
            if (made) {
                forgetEmpty(file); // a file this start made and could not fill is no database to refuse next time
            }
            throw new StoreException("cannot bring the database " + file + " up to date: " + firstLine(e));
        }
        try {
            Connection c = DriverManager.getConnection(url);
            try (Statement s = c.createStatement()) {
                s.execute("PRAGMA journal_mode=WAL");
                // FULL: a committed request survives a power cut too, not only a killed process.
                s.execute("PRAGMA synchronous=FULL");
                s.execute("PRAGMA foreign_keys=ON");
                s.execute("PRAGMA busy_timeout=5000"); // kbh users may write while the server runs
            }
            return new Store(file, file.toString(), null, c);
        } catch (SQLException e) {
            throw new StoreException("cannot open the database " + file + ": " + e.getMessage());
        }
    }

    /**
     * Opens a PostgreSQL store, {@code postgresql://USER:PASSWORD@HOST:PORT/DATABASE} (or the same after
     * {@code jdbc:}), and migrates its schema. The database and its user must exist; the user must own the database
     * (or its schema {@code public}), since the migrations make the tables.
     *
     * @throws StoreException saying what a store URL looks like, or naming HOST:PORT and why it cannot be used
     */
    public static Store open(String url) {
        PostgresUrl pg = PostgresUrl.parse(url);
        Connection c = PostgresConnection.open(pg); // first: its refusal says why in words, Flyway's would not
        try {
            Migrations.migrate(pg.jdbc(), pg.user(), pg.password(), Migrations.Dialect.POSTGRESQL);
        } catch (FlywayException | SQLException e) {
            closeQuietly(c);
            throw new StoreException("cannot bring the PostgreSQL store " + pg + " up to date: " + firstLine(e));
        }
        return new Store(null, pg.toString(), pg, c);
    }

    private static void closeQuietly(Connection c) {
        try {
            c.close();
        } catch (SQLException e) {
            // a connection that cannot even close is gone already
        }
    }

    /**
     * A database file of 0 bytes is not a new folder: SQLite would take it for one, and the server would make a new
     * manager and number requests from 1 beside a -wal that may hold them all. A KBH database is never empty (the
     * file this method makes is migrated at once), so it was cut or replaced: the person decides.
     */
    private static void refuseEmpty(Path file) throws IOException {
        if (Files.exists(file) && Files.size(file) == 0) {
            throw new StoreException("the database " + file + " is empty (0 bytes), so it was cut or replaced: restore"
                    + " it, with its -wal if there is one, from a copy of the whole data folder, or remove it to start"
                    + " a new data folder with a new manager");
        }
    }

    private static void forgetEmpty(Path file) {
        try {
            if (Files.size(file) == 0) {
                Files.delete(file);
            }
        } catch (IOException e) {
            // the next start says the file is empty, and what to do
        }
    }

    private static String firstLine(Exception e) {
        String m = String.valueOf(e.getMessage());
        int nl = m.indexOf('\n');
        return nl < 0 ? m : m.substring(0, nl);
    }

    /** @return true for a PostgreSQL store, false for a data folder's SQLite file */
    boolean onPostgresql() {
        return postgres != null;
    }

    /** @return the database file; null for a PostgreSQL store */
    public Path file() {
        return file;
    }

    /** @return the database file, or the PostgreSQL store's URL without its password: what messages name */
    public String where() {
        return where;
    }

    // ---- users

    /** A user account: the id, the bcrypt hash of the secret, and the failed log-ins since the last good one. */
    public record UserRow(String id, String secretHash, String createdAt, int failedLogins, long lockedUntil) {
    }

    /** @return false when the id is taken */
    public synchronized boolean addUser(String id, String secretHash) {
        // One statement: two processes on one PostgreSQL store that add the same id get one true and one false.
        return update("INSERT INTO users(id, secret_hash, created_at) VALUES (?, ?, ?) ON CONFLICT(id) DO NOTHING", id,
                secretHash, now()) == 1;
    }

    /** @return false when there is no such user */
    public synchronized boolean setSecret(String id, String secretHash) {
        return update("UPDATE users SET secret_hash = ?, failed_logins = 0, locked_until = 0 WHERE id = ?",
                secretHash, id) == 1;
    }

    /** @return false when there is no such user */
    public synchronized boolean removeUser(String id) {
        return update("DELETE FROM users WHERE id = ?", id) == 1;
    }

    /** Records the failed log-ins of a user and until when (epoch ms) the account is locked. */
    public synchronized void setFailures(String id, int failed, long lockedUntil) {
        update("UPDATE users SET failed_logins = ?, locked_until = ? WHERE id = ?", failed, lockedUntil, id);
    }

    /**
     * What claiming a log-in attempt came to.
     *
     * @param attempt the attempt's number in a row (1 to the maximum), 0 when the account is locked, -1 when there
     *     is no such user
     * @param lockedUntil until when (epoch ms) a locked account stays locked
     */
    public record Claim(int attempt, long lockedUntil) {
    }

    /**
     * Counts a log-in attempt before its secret is checked, in one statement, so that parallel attempts cannot
     * all read the same count: the attempt that reaches {@code max} locks the account at once (a right secret
     * lifts the lock again), and a locked account's attempts are not counted nor checked. A lock that has run
     * out starts the count again.
     */
    public synchronized Claim claimLoginAttempt(String id, long now, int max, long lockMillis) {
        // SET reads the old row: the count starts again after a lock (locked_until > 0 yet <= now, by the WHERE).
        List<Integer> n = returning("UPDATE users SET"
                + " failed_logins = (CASE WHEN locked_until > 0 THEN 0 ELSE failed_logins END) + 1,"
                + " locked_until = CASE WHEN (CASE WHEN locked_until > 0 THEN 0 ELSE failed_logins END) + 1 >= ?"
                + " THEN ? ELSE 0 END"
                + " WHERE id = ? AND locked_until <= ? RETURNING failed_logins", rs -> rs.getInt(1), max,
                now + lockMillis, id, now);
        if (!n.isEmpty()) {
            return new Claim(n.get(0), 0);
        }
        UserRow row = user(id);
        return row == null ? new Claim(-1, 0) : new Claim(0, row.lockedUntil());
    }

    /** @return the user, or null */
    public synchronized UserRow user(String id) {
        List<UserRow> r = users("SELECT id, secret_hash, created_at, failed_logins, locked_until FROM users WHERE id = ?",
                id);
        return r.isEmpty() ? null : r.get(0);
    }

    /** @return every user, by id */
    public synchronized List<UserRow> users() {
        return users("SELECT id, secret_hash, created_at, failed_logins, locked_until FROM users ORDER BY id");
    }

    private List<UserRow> users(String sql, Object... args) {
        return query(sql, rs -> new UserRow(rs.getString(1), rs.getString(2), rs.getString(3), rs.getInt(4),
                rs.getLong(5)), args);
    }

    // ---- requests

    /**
     * A request as the journal keeps it; the item fields are null outside the office; robot is the robot of the
     * fleet that holds or held it last (null while it waits for one, and for requests of a lone robot's journal
     * before the fleet's).
     */
    public record RequestRow(long id, String service, String requestedBy, String requestedFor, String from,
            String to, String itemCategory, Boolean itemConfidential, Boolean itemUrgent, String state,
            String reason, String robot) {
    }

    /** Records an accepted request and its first state, in one transaction. */
    public synchronized void insertRequest(RequestRow r, int run, long simMs) {
        insertRequest(r, run, simMs, null, null);
    }

    /** A client's Idempotency-Key and the hash of the body it came with. */
    public record Idempotency(String key, String bodyHash) {
    }

    /**
     * Records an accepted request, with the client's Idempotency-Key (or null), its first state and the audit log's
     * line of who asked for it (or null), in one transaction: one commit, and neither is written without the other.
     */
    public synchronized void insertRequest(RequestRow r, int run, long simMs, Idempotency key, AuditLine audit) {
        inTransaction(() -> insertRows(r, run, simMs, key, audit));
    }

    private void insertRows(RequestRow r, int run, long simMs, Idempotency key, AuditLine audit) {
        String at = now();
        if (audit != null) {
            update("INSERT INTO audit(at, user_id, action, outcome, rule, detail) VALUES (?, ?, ?, ?, ?, ?)", at,
                    audit.user(), audit.action(), "allowed", null, audit.detail());
        }
        update("INSERT INTO requests(id, service, requested_by, requested_for, from_place, to_place, item_category,"
                + " item_confidential, item_urgent, state, reason, accepted_at, updated_at, idempotency_key,"
                + " idempotency_hash, robot) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", r.id(),
                r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to(), r.itemCategory(),
                flag(r.itemConfidential()), flag(r.itemUrgent()), r.state(), r.reason(), at, at,
                key == null ? null : key.key(), key == null ? null : key.bodyHash(), r.robot());
        update("INSERT INTO request_states(request_id, state, reason, run, sim_ms, at) VALUES (?, ?, ?, ?, ?, ?)",
                r.id(), r.state(), r.reason(), run, simMs, at);
    }

    /**
     * Records a new request into the pool of a shared database, numbered by the database: the next id after the
     * largest ever given, taken under a lock of the table, so that two processes never give one id twice. Its row,
     * first state, Idempotency-Key and audit line are written in one transaction, as {@link #insertRequest} does.
     *
     * @param rowFor the request, given its id (a fleet policy's decision names it): the id in the row is not read;
     *     its robot, when it names one, is reserved the request: it gets the lease, as if it had claimed it, for
     *     {@code leaseMillis} (PostgreSQL only); asked while the table is locked
     * @return the id it was given
     */
    public synchronized long insertNewRequest(java.util.function.LongFunction<RequestRow> rowFor, int run, long simMs,
            Idempotency key, AuditLine audit, long leaseMillis) {
        long[] id = new long[1];
        inTransaction(() -> {
            if (onPostgresql()) {
                // Readers go on; a second writer of a new id waits for this commit.
                update("LOCK TABLE requests IN SHARE ROW EXCLUSIVE MODE");
            }
            id[0] = query("SELECT COALESCE(MAX(id), 0) + 1 FROM requests", rs -> rs.getLong(1)).get(0);
            RequestRow r = rowFor.apply(id[0]);
            RequestRow numbered = new RequestRow(id[0], r.service(), r.requestedBy(), r.requestedFor(), r.from(),
                    r.to(), r.itemCategory(), r.itemConfidential(), r.itemUrgent(), r.state(), r.reason(), r.robot());
            insertRows(numbered, run, simMs, key, audit == null ? null : new AuditLine(audit.user(), audit.action(),
                    audit.detail().replace("request ?", "request " + id[0])));
            if (r.robot() != null && onPostgresql()) {
                update("UPDATE requests SET lease_robot = robot, lease_until = now() + ? * interval '1 millisecond'"
                        + " WHERE id = ?", leaseMillis, id[0]);
            }
        });
        return id[0];
    }

    /** Records a request's new state and the change, in one transaction. */
    public synchronized void updateState(long id, String state, String reason, int run, long simMs) {
        inTransaction(() -> {
            String at = now();
            update("UPDATE requests SET state = ?, reason = ?, updated_at = ? WHERE id = ?", state, reason, at, id);
            update("INSERT INTO request_states(request_id, state, reason, run, sim_ms, at) VALUES (?, ?, ?, ?, ?, ?)",
                    id, state, reason, run, simMs, at);
        });
    }

    /**
     * Records that another robot of the fleet holds a request now (a hand-on, or a request that waited for a
     * robot), with its state there and the change, in one transaction.
     */
    public synchronized void handOn(long id, String robot, String state, String reason, int run, long simMs) {
        inTransaction(() -> {
            String at = now();
            update("UPDATE requests SET robot = ?, state = ?, reason = ?, updated_at = ? WHERE id = ?", robot, state,
                    reason, at, id);
            update("INSERT INTO request_states(request_id, state, reason, run, sim_ms, at) VALUES (?, ?, ?, ?, ?, ?)",
                    id, state, reason, run, simMs, at);
        });
    }

    /** The columns {@link #requestRow} reads, in its order. */
    static final String REQUEST_COLUMNS = "id, service, requested_by, requested_for, from_place, to_place,"
            + " item_category, item_confidential, item_urgent, state, reason, robot";
    /** The states a request ends in. */
    static final String FINISHED = "('completed', 'failed', 'cancelled')";

    /** @return every request, by id */
    public synchronized List<RequestRow> requests() {
        return requests("SELECT " + REQUEST_COLUMNS + " FROM requests ORDER BY id");
    }

    /** @return the requests not completed, failed nor cancelled, by id */
    public synchronized List<RequestRow> outstanding() {
        return requests("SELECT " + REQUEST_COLUMNS + " FROM requests WHERE state NOT IN " + FINISHED + " ORDER BY id");
    }

    /** A request a user made with an Idempotency-Key: its id and the hash of the body it came with. */
    public record Keyed(long id, String bodyHash) {
    }

    /** @return the request the user made with this Idempotency-Key, or null */
    public synchronized Keyed byIdempotencyKey(String user, String key) {
        List<Keyed> r = query("SELECT id, idempotency_hash FROM requests WHERE requested_by = ? AND idempotency_key = ?",
                rs -> new Keyed(rs.getLong(1), rs.getString(2)), user, key);
        return r.isEmpty() ? null : r.get(0);
    }

    /** @return the request, or null */
    public synchronized RequestRow request(long id) {
        List<RequestRow> r = query("SELECT " + REQUEST_COLUMNS + " FROM requests WHERE id = ?", Store::requestRow, id);
        return r.isEmpty() ? null : r.get(0);
    }

    /** @return the largest request id ever given, or 0 */
    public synchronized long maxRequestId() {
        return query("SELECT COALESCE(MAX(id), 0) FROM requests", rs -> rs.getLong(1)).get(0);
    }

    private List<RequestRow> requests(String sql) {
        return query(sql, Store::requestRow);
    }

    static RequestRow requestRow(ResultSet rs) throws SQLException {
        return new RequestRow(rs.getLong(1), rs.getString(2), rs.getString(3), rs.getString(4), rs.getString(5),
                rs.getString(6), rs.getString(7), bool(rs, 8), bool(rs, 9), rs.getString(10), rs.getString(11),
                rs.getString(12));
    }

    private static Boolean bool(ResultSet rs, int col) throws SQLException {
        int v = rs.getInt(col);
        return rs.wasNull() ? null : v != 0;
    }

    private static Integer flag(Boolean b) {
        return b == null ? null : b ? 1 : 0;
    }

    // ---- stored facts

    /** A stored fact: its kind (module:name/arity), key (first argument) and text. */
    public record FactRow(String kind, String key, String text) {
    }

    /** @return the stored facts of a kind, in order */
    public synchronized List<FactRow> facts(String kind) {
        return query("SELECT kind, key, text FROM facts WHERE kind = ? ORDER BY position",
                rs -> new FactRow(rs.getString(1), rs.getString(2), rs.getString(3)), kind);
    }

    /** Stores every fact of a kind, in order, in one transaction (the import at the first start). */
    public synchronized void importFacts(String kind, List<FactRow> facts) {
        inTransaction(() -> {
            int position = 0;
            // SQLite keeps its own statement (it deletes the old row, so the rowid order of ties in position is
            // as before); PostgreSQL has no INSERT OR REPLACE and updates the row in place.
            String insert = postgres == null
                    ? "INSERT OR REPLACE INTO facts(kind, key, text, position) VALUES (?, ?, ?, ?)"
                    : "INSERT INTO facts(kind, key, text, position) VALUES (?, ?, ?, ?) ON CONFLICT(kind, key)"
                    + " DO UPDATE SET text = excluded.text, position = excluded.position";
            for (FactRow f : facts) {
                update(insert, kind, f.key(), f.text(), position++);
            }
        });
    }

    /** @return true when the fact replaced one of the same key; false when it was added at the end */
    public synchronized boolean putFact(String kind, String key, String text) {
        if (postgres == null) {
            return putFactNow(kind, key, text);
        }
        // Another process may put a fact of the kind at the same moment: one at a time, or both would take the same
        // position, or both insert the same new key.
        boolean[] replaced = new boolean[1];
        inTransaction(() -> {
            lockOnPostgresql("facts " + kind);
            replaced[0] = putFactNow(kind, key, text);
        });
        return replaced[0];
    }

    private boolean putFactNow(String kind, String key, String text) {
        if (update("UPDATE facts SET text = ? WHERE kind = ? AND key = ?", text, kind, key) == 1) {
            return true;
        }
        long next = query("SELECT COALESCE(MAX(position), -1) + 1 FROM facts WHERE kind = ?", rs -> rs.getLong(1),
                kind).get(0);
        update("INSERT INTO facts(kind, key, text, position) VALUES (?, ?, ?, ?)", kind, key, text, next);
        return false;
    }

    /** @return false when there was no such fact */
    public synchronized boolean removeFact(String kind, String key) {
        return update("DELETE FROM facts WHERE kind = ? AND key = ?", kind, key) == 1;
    }

    /** @return true once facts of the kind were imported */
    public synchronized boolean hasFacts(String kind) {
        return query("SELECT COUNT(*) FROM facts WHERE kind = ?", rs -> rs.getLong(1), kind).get(0) > 0
                || setting("imported " + kind) != null;
    }

    // ---- events, audit, runs, settings

    /** Appends a timeline event. */
    public synchronized void appendEvent(int run, long simMs, String kind, long requestId, String text) {
        update("INSERT INTO events(run, sim_ms, kind, request_id, text) VALUES (?, ?, ?, ?, ?)", run, simMs, kind,
                requestId == 0 ? null : requestId, text);
    }

    /** A timeline event to append. */
    public record EventRow(long simMs, String kind, long requestId, String text) {
    }

    /** Appends events in order, in one transaction: one commit for what the timeline said meanwhile. */
    public synchronized void appendEvents(int run, List<EventRow> events) {
        inTransaction(() -> {
            for (EventRow e : events) {
                appendEvent(run, e.simMs(), e.kind(), e.requestId(), e.text());
            }
        });
    }

    /** An allowed action for the audit log, written with what it changed. */
    public record AuditLine(String user, String action, String detail) {
    }

    /** One line of the audit log. */
    public record AuditRow(long seq, String at, String user, String action, String outcome, String rule,
            String detail) {
    }

    /** Records who did what, and whether it was allowed. */
    public synchronized void audit(String user, String action, String outcome, String rule, String detail) {
        update("INSERT INTO audit(at, user_id, action, outcome, rule, detail) VALUES (?, ?, ?, ?, ?, ?)", now(), user,
                action, outcome, rule, detail);
    }

    /** @return the last lines of the audit log, oldest first */
    public synchronized List<AuditRow> audit(int last) {
        List<AuditRow> rows = query("SELECT seq, at, user_id, action, outcome, rule, detail FROM audit"
                + " ORDER BY seq DESC LIMIT ?", rs -> new AuditRow(rs.getLong(1), rs.getString(2), rs.getString(3),
                rs.getString(4), rs.getString(5), rs.getString(6), rs.getString(7)), last);
        java.util.Collections.reverse(rows);
        return rows;
    }

    /** @return the number of this start of the server, 1 for the first */
    public synchronized int startRun(String setting, String world) {
        // The row's own number, not MAX(run): processes sharing a PostgreSQL store may start at the same moment.
        return returning("INSERT INTO runs(started_at, setting, world) VALUES (?, ?, ?) RETURNING run",
                rs -> rs.getInt(1), now(), setting, world).get(0);
    }

    /** @return a setting of the data folder, or null */
    public synchronized String setting(String key) {
        List<String> r = query("SELECT value FROM settings WHERE key = ?", rs -> rs.getString(1), key);
        return r.isEmpty() ? null : r.get(0);
    }

    /** Stores a setting of the data folder. */
    public synchronized void putSetting(String key, String value) {
        update("INSERT INTO settings(key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value",
                key, value);
    }

    /**
     * Reads a setting and stores what the change makes of it (null removes it), in one transaction: of two
     * servers that swap at once, the second's write is refused by SQLite and it fails; on PostgreSQL the second
     * waits for the first and reads what it wrote.
     */
    public synchronized void swapSetting(String key, java.util.function.UnaryOperator<String> change) {
        inTransaction(() -> {
            if (postgres != null) {
                // READ COMMITTED would let both read the old value; a lock on the key, held to the commit, cannot.
                lockOnPostgresql("setting " + key);
            }
            String next = change.apply(setting(key));
            if (next == null) {
                update("DELETE FROM settings WHERE key = ?", key);
            } else {
                putSetting(key, next);
            }
        });
    }

    /** Inside a transaction on PostgreSQL: waits for, then holds to the commit, the store's lock of that name. */
    private void lockOnPostgresql(String name) {
        query("SELECT pg_advisory_xact_lock(?, hashtext(?))", rs -> null, LOCKS, name);
    }

    @Override
    public synchronized void close() {
        try {
            db.close();
        } catch (SQLException e) {
            // closing at exit: nothing is left to save
        }
    }

    // ---- JDBC plumbing

    /** Reads one row of a result (for the store's own classes too: the {@link RequestPool}). */
    interface Row<T> {
        T read(ResultSet rs) throws SQLException;
    }

    <T> List<T> query(String sql, Row<T> row, Object... args) {
        try (PreparedStatement ps = prepare(sql, args); ResultSet rs = ps.executeQuery()) {
            List<T> out = new ArrayList<>();
            while (rs.next()) {
                out.add(row.read(rs));
            }
            return out;
        } catch (SQLException e) {
            throw failed("read", e);
        }
    }

    /** A write that answers rows (UPDATE ... RETURNING): it fails, and clears a failure, as a write does. */
    <T> List<T> returning(String sql, Row<T> row, Object... args) {
        try (PreparedStatement ps = prepare(sql, args); ResultSet rs = ps.executeQuery()) {
            List<T> out = new ArrayList<>();
            while (rs.next()) {
                out.add(row.read(rs));
            }
            if (db.getAutoCommit()) {
                writeFailure = null;
            }
            return out;
        } catch (SQLException e) {
            throw failed("written", e);
        }
    }

    int update(String sql, Object... args) {
        try (PreparedStatement ps = prepare(sql, args)) {
            int n = ps.executeUpdate();
            if (db.getAutoCommit()) {
                writeFailure = null; // committed: the disk takes writes again
            }
            return n;
        } catch (SQLException e) {
            throw failed("written", e);
        }
    }

    private PreparedStatement prepare(String sql, Object... args) throws SQLException {
        PreparedStatement ps = connection().prepareStatement(sql);
        for (int i = 0; i < args.length; i++) {
            ps.setObject(i + 1, args[i]);
        }
        return ps;
    }

    /**
     * @return the connection; on PostgreSQL a new one when the last was lost, but never inside a transaction (its
     *     statements must all go to the connection that began it)
     */
    private Connection connection() throws SQLException {
        if (lost && !transaction) {
            closeQuietly(db);
            db = PostgresConnection.connect(postgres);
            lost = false;
        }
        return db;
    }

    private void inTransaction(Runnable work) {
        try {
            connection().setAutoCommit(false);
        } catch (SQLException e) {
            throw failed("written", e);
        }
        transaction = true;
        try {
            work.run();
            db.commit();
            writeFailure = null;
        } catch (SQLException e) {
            // A COMMIT refused for a full disk may leave the transaction open: it must not commit later by surprise.
            rollbackQuietly();
            throw failed("written", e);
        } catch (RuntimeException e) {
            rollbackQuietly();
            throw e;
        } finally {
            transaction = false;
            try {
                db.setAutoCommit(true);
            } catch (SQLException e) {
                // nothing left to commit: SQLite ended the failed transaction itself
            }
        }
    }

    private void rollbackQuietly() {
        try {
            db.rollback();
        } catch (SQLException e) {
            // SQLite rolled back itself (SQLITE_FULL does): the failure that matters is the one thrown
        }
    }

    /**
     * A failed read or write: the log gets SQLite's words and the file; the person gets a sentence that names
     * neither (the database's path and SQLite's codes are the server's business), and the health check the same.
     */
    private StoreException failed(String how, SQLException e) {
        if (postgres != null) {
            lost |= PostgresConnection.lost(e);
            String sentence = "the server's database could not be " + how + " (" + PostgresConnection.why(e) + ")";
            if (how.equals("written")) {
                writeFailure = sentence;
            }
            return new StoreException("the PostgreSQL store " + where + " could not be " + how + ": " + e.getMessage()
                    + " (SQLSTATE " + e.getSQLState() + ")", sentence);
        }
        String why = switch (e.getErrorCode() & 0xff) { // sqlite-jdbc's vendor code is SQLite's (extended) result code
            case 13 -> "the disk is full"; // SQLITE_FULL
            case 8 -> "its files are read-only"; // SQLITE_READONLY
            case 5, 6 -> "another program holds it locked"; // SQLITE_BUSY, SQLITE_LOCKED
            case 10 -> "the disk reported an input/output error"; // SQLITE_IOERR
            case 11, 26 -> "the database is damaged"; // SQLITE_CORRUPT, SQLITE_NOTADB
            default -> "the database reported an error";
        };
        String sentence = "the server's data folder could not be " + how + " (" + why + ")";
        if (how.equals("written")) {
            writeFailure = sentence;
        }
        return new StoreException("the database " + file + " could not be " + how + ": " + e.getMessage(), sentence);
    }

    /** @return null while the last write was committed; else why it was not, in a sentence for the health check */
    public String writeFailure() {
        return writeFailure;
    }

    private static String now() {
        return Instant.now().toString();
    }
}
