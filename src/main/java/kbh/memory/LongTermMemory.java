package kbh.memory;

import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.flywaydb.core.api.FlywayException;

/**
 * The Memory Manager's Long-Term Memory (section 4.2): every experience, archived in SQLite through JDBC, in the
 * schema of {@code db/migration/V3__memory.sql} (the same migrations as the server's data folder, so a
 * {@code kbh serve} folder's database is a memory too). One connection, every method synchronized.
 */
public final class LongTermMemory implements AutoCloseable {
    private static final AtomicInteger VOLATILE = new AtomicInteger();

    private final String where;
    private final Connection db;
    private final ExperienceTables tables;

    private LongTermMemory(String where, Connection db, boolean postgres) {
        this.where = where;
        this.db = db;
        this.tables = new ExperienceTables(db, postgres);
    }

    /**
     * Opens a memory file (or a server's database), creating it when new, and brings its schema up to date.
     *
     * @throws MemoryException naming the file when it cannot be opened or migrated
     */
    public static LongTermMemory open(Path file) {
        String url = "jdbc:sqlite:" + file.toAbsolutePath();
        migrate(url, file.toString());
        try {
            Connection c = DriverManager.getConnection(url);
            try (Statement s = c.createStatement()) {
                s.execute("PRAGMA journal_mode=WAL");
                s.execute("PRAGMA foreign_keys=ON");
                s.execute("PRAGMA busy_timeout=5000"); // the server's store writes to the same file
            }
            return new LongTermMemory(file.toString(), c, false);
        } catch (SQLException e) {
            throw new MemoryException("cannot open the memory " + file + ": " + e.getMessage());
        }
    }

    /**
     * Opens the memory in a PostgreSQL database (a {@code kbh serve} store's, which robot processes share), and
     * brings its schema up to date.
     *
     * @param jdbcUrl the driver's URL, {@code jdbc:postgresql://HOST:PORT/DATABASE}
     * @param where the database as messages name it, without the password
     * @throws MemoryException naming the database when it cannot be opened or migrated
     */
    public static LongTermMemory onPostgresql(String jdbcUrl, String user, String password, String where) {
        try {
            Migrations.migrate(jdbcUrl, user, password, Migrations.Dialect.POSTGRESQL);
        } catch (FlywayException | SQLException e) {
            throw new MemoryException("cannot bring the memory " + where + " up to date: " + firstLine(e));
        }
        try {
            return new LongTermMemory(where, DriverManager.getConnection(jdbcUrl, user, password), true);
        } catch (SQLException e) {
            throw new MemoryException("cannot open the memory " + where + ": " + firstLine(e));
        }
    }

    private static String firstLine(Exception e) {
        String m = String.valueOf(e.getMessage());
        return m.contains("\n") ? m.substring(0, m.indexOf('\n')) : m;
    }

    /**
     * @return an empty memory that lives only as long as this process (a headless run without --memory): only the
     *     memory's own tables, made from V3__memory.sql and V5__memory_totals.sql directly (Flyway's start-up cost a
     *     headless run about 1.5 s)
     */
    public static LongTermMemory inMemory() {
        String url = "jdbc:sqlite:file:kbh-memory-" + VOLATILE.incrementAndGet() + "?mode=memory&cache=shared";
        try {
            Connection c = DriverManager.getConnection(url); // held open: the database lives while it does
            try (Statement s = c.createStatement()) {
                s.execute("PRAGMA foreign_keys=ON");
                for (String schema : SCHEMAS) {
                    for (String statement : schemaSql(schema).split(";")) {
                        if (!statement.isBlank()) {
                            s.execute(statement);
                        }
                    }
                }
            }
            return new LongTermMemory("(in memory)", c, false);
        } catch (SQLException | java.io.IOException e) {
            throw new MemoryException("cannot make an in-memory memory: " + e.getMessage());
        }
    }

    /** The migrations that make the memory's own tables, in order. */
    private static final String[] SCHEMAS = {"/db/migration/V3__memory.sql", "/db/migration/V5__memory_totals.sql"};

    private static String schemaSql(String schema) throws java.io.IOException {
        return Migrations.sqliteText(schema).replaceAll("--[^\n]*", "");
    }

    private static void migrate(String url, String what) {
        try {
            Migrations.migrate(url, null, null, Migrations.Dialect.SQLITE);
        } catch (FlywayException | SQLException e) {
            throw new MemoryException("cannot bring the memory " + what + " up to date: " + firstLine(e));
        }
    }

    /** @return the file it is kept in, or "(in memory)" */
    public String where() {
        return where;
    }

    /** @return the number the next shift (run) on this memory gets: one more than the last stored */
    public synchronized int nextShift() {
        return tables.queryInt("SELECT COALESCE(MAX(shift), 0) + 1 FROM experiences") ;
    }

    /** Archives one experience, stamped with the wall-clock date it is stored on (for retention only). */
    public synchronized void archive(Experience e, LocalDate storedOn) {
        tables.insert(e, storedOn);
    }

    /** @return the mean duration of every from->to leg the robot arrived at, with how many legs it learned from */
    public synchronized List<Recall.LegDuration> legDurations() {
        return tables.legDurations(null, null);
    }

    /** @return the learned duration of one leg, or null when the robot never drove it to the end */
    public synchronized Recall.LegDuration legDuration(String from, String to) {
        List<Recall.LegDuration> r = tables.legDurations(from, to);
        return r.isEmpty() ? null : r.get(0);
    }

    /** @return for each receiver and hour of the simulated day, how often they were absent */
    public synchronized List<Recall.AbsenceRate> absenceRates() {
        return tables.absenceRates();
    }

    /** @return each receiver's last hand-over attempts, most recent first (at most {@code perPerson} each) */
    public synchronized List<Recall.RecentHandOver> recentHandOvers(int perPerson) {
        return tables.recentHandOvers(perPerson);
    }

    /** @return every stored experience, oldest first */
    public synchronized List<Stored> experiences() {
        return tables.experiences();
    }

    /**
     * An experience as stored.
     *
     * @param id its row id
     * @param storedOn the wall-clock date it was stored on
     */
    public record Stored(long id, String storedOn, Experience experience) {
    }

    /** @return how many experiences were erased: every one that mentions the person, in any table */
    public synchronized int forgetPerson(String personId) {
        return tables.forgetPerson(personId);
    }

    /** @return how many experiences stored before the date were erased */
    public synchronized int forgetBefore(LocalDate date) {
        return tables.forgetBefore(date);
    }

    /**
     * Erases what is older than the retention limit.
     *
     * @return how many experiences were erased
     */
    public synchronized int prune(int retentionDays, LocalDate today) {
        if (retentionDays < 1) {
            throw new IllegalArgumentException("the retention limit must be at least 1 day, not " + retentionDays);
        }
        return tables.forgetBefore(today.minusDays(retentionDays));
    }

    @Override
    public synchronized void close() {
        try {
            db.close();
        } catch (SQLException e) {
            throw new MemoryException("cannot close the memory " + where + ": " + e.getMessage());
        }
    }

    /** For the tables' helper: one statement with arguments. */
    static PreparedStatement prepare(Connection db, String sql, Object... args) throws SQLException {
        PreparedStatement ps = db.prepareStatement(sql);
        for (int i = 0; i < args.length; i++) {
            ps.setObject(i + 1, args[i]);
        }
        return ps;
    }

    /** A row reader that may throw. */
    interface Row<T> {
        T read(ResultSet rs) throws SQLException;
    }

    static <T> List<T> rows(Connection db, Row<T> row, String sql, Object... args) {
        try (PreparedStatement ps = prepare(db, sql, args); ResultSet rs = ps.executeQuery()) {
            List<T> out = new ArrayList<>();
            while (rs.next()) {
                out.add(row.read(rs));
            }
            return out;
        } catch (SQLException e) {
            throw new MemoryException("the memory cannot answer (" + e.getMessage() + ")");
        }
    }
}
