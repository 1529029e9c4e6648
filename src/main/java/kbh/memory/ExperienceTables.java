package kbh.memory;

import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;

/**
 * The SQL of the Long-Term Memory: writing, reading and erasing experiences (callers hold the memory's lock).
 * Recall reads kept aggregates (V5__memory_totals.sql), updated in the transaction that archives an experience and
 * rebuilt in the one that erases experiences: a few rows a route, receiver and hour, whatever is stored. The same
 * SQL serves SQLite and PostgreSQL, but for the few words they spell differently; PostgreSQL's {@code rowid} columns
 * and {@code mentions} function are made by V8__memory_on_postgresql.sql.
 */
final class ExperienceTables {
    /** How many of each receiver's last hand-over attempts are kept for recall (as V5__memory_totals.sql says). */
    static final int KEPT_RECENT = 10;

    /** The recent hand-overs' order: the latest first. */
    private static final String LATEST_FIRST = "shift DESC, sim_ms DESC, experience_id DESC, seq DESC";

    /** The kept aggregates, made anew from the experiences (the same statements as V5__memory_totals.sql). */
    private static final String[] REBUILD_TOTALS = {
        "DELETE FROM leg_totals",
        "INSERT INTO leg_totals SELECT from_place, to_place, SUM(sim_end_ms - sim_start_ms), COUNT(*)"
            + " FROM experience_legs WHERE outcome = 'arrived' AND counted = 1 AND from_place IS NOT NULL"
            + " GROUP BY from_place, to_place",
        "DELETE FROM absence_totals",
        "INSERT INTO absence_totals SELECT receiver, hour_of_day, SUM(1 - present), COUNT(*) FROM experience_hand_overs"
            + " GROUP BY receiver, hour_of_day",
        "DELETE FROM recent_hand_overs",
        "INSERT INTO recent_hand_overs SELECT receiver, shift, sim_ms, experience_id, seq, present FROM (SELECT"
            + " h.receiver, e.shift, h.sim_ms, h.experience_id, h.seq, h.present, ROW_NUMBER() OVER (PARTITION BY"
            + " h.receiver ORDER BY e.shift DESC, h.sim_ms DESC, e.id DESC, h.seq DESC) AS ago FROM"
            + " experience_hand_overs h JOIN experiences e ON e.id = h.experience_id) AS ranked WHERE ago <= "
            + KEPT_RECENT, // named: PostgreSQL 15 wants a subquery in FROM named, SQLite takes the name too
    };
    /** The namespace of the memory's advisory locks on PostgreSQL ("kbm"), apart from the store's and Flyway's. */
    private static final int LOCKS = 0x6b626d;
    private static final String[] CHILDREN = {"experience_legs", "experience_hand_overs", "experience_brakes",
        "experience_cancellations", "experience_replans"};

    private final Connection db;
    /** False for SQLite. */
    private final boolean postgres;
    /** "Is the same as", NULL as NULL: SQLite's IS, which PostgreSQL spells out. */
    private final String same;

    ExperienceTables(Connection db, boolean postgres) {
        this.db = db;
        this.postgres = postgres;
        this.same = postgres ? "IS NOT DISTINCT FROM" : "IS";
    }

    int queryInt(String sql, Object... args) {
        return LongTermMemory.rows(db, rs -> rs.getInt(1), sql, args).get(0);
    }

    void insert(Experience e, LocalDate storedOn) {
        try {
            db.setAutoCommit(false);
            lockTotals();
            String insert = "INSERT INTO experiences(shift, request_id, service, requested_by, requested_for, outcome,"
                    + " reason, sim_start_ms, sim_end_ms, stored_on) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";
            Object[] values = {e.shift(), e.requestId(), e.service(), e.requestedBy(), e.requestedFor(), e.outcome(),
                e.reason(), e.simStartMs(), e.simEndMs(), storedOn.toString()};
            long id = postgres ? returnedId(insert + " RETURNING id", values) : insertedRowid(insert, values);
            int seq = 0;
            for (Experience.Leg l : e.legs()) {
                boolean copy = queryInt("SELECT COUNT(*) FROM experience_legs l JOIN experiences e ON e.id = l.experience_id"
                        + " WHERE e.shift = ? AND l.sim_start_ms = ? AND l.from_place " + same + " ? AND l.to_place = ?"
                        + " AND l.counted = 1", e.shift(), l.simStartMs(), l.from(), l.to()) > 0;
                update("INSERT INTO experience_legs VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", id, ++seq, l.from(), l.to(),
                        Double.isNaN(l.plannedMetres()) ? null : l.plannedMetres(), l.drivenMetres(), l.simStartMs(),
                        l.simEndMs(), l.outcome(), copy ? 0 : 1);
                if (!copy && l.from() != null && l.outcome().equals("arrived")) {
                    update("INSERT INTO leg_totals VALUES (?, ?, ?, 1) ON CONFLICT(from_place, to_place) DO UPDATE"
                            + " SET total_ms = leg_totals.total_ms + excluded.total_ms, legs = leg_totals.legs + 1",
                            l.from(), l.to(), l.simEndMs() - l.simStartMs());
                }
            }
            seq = 0;
            for (Experience.HandOver h : e.handOvers()) {
                update("INSERT INTO experience_hand_overs VALUES (?, ?, ?, ?, ?, ?)", id, ++seq, h.receiver(),
                        h.present() ? 1 : 0, h.simMs(), h.hourOfDay());
                update("INSERT INTO absence_totals VALUES (?, ?, ?, 1) ON CONFLICT(receiver, hour_of_day) DO UPDATE"
                        + " SET absent = absence_totals.absent + excluded.absent,"
                        + " attempts = absence_totals.attempts + 1",
                        h.receiver(), h.hourOfDay(), h.present() ? 0 : 1);
                update("INSERT INTO recent_hand_overs VALUES (?, ?, ?, ?, ?, ?)", h.receiver(), e.shift(), h.simMs(), id,
                        seq, h.present() ? 1 : 0);
                update("DELETE FROM recent_hand_overs WHERE receiver = ? AND rowid NOT IN (SELECT rowid FROM"
                        + " recent_hand_overs WHERE receiver = ? ORDER BY " + LATEST_FIRST + " LIMIT " + KEPT_RECENT + ")",
                        h.receiver(), h.receiver());
            }
            notes("experience_brakes", id, e.brakes());
            notes("experience_cancellations", id, e.cancellations());
            notes("experience_replans", id, e.replans());
            db.commit();
        } catch (SQLException ex) {
            rollback();
            throw new MemoryException("cannot store an experience (" + ex.getMessage() + ")");
        } catch (RuntimeException ex) {
            rollback(); // a read inside failed: what was written must not be committed by autoCommit() below
            throw ex;
        } finally {
            autoCommit();
        }
    }

    private long returnedId(String insert, Object[] values) throws SQLException {
        try (PreparedStatement ps = LongTermMemory.prepare(db, insert, values); ResultSet rs = ps.executeQuery()) {
            rs.next();
            return rs.getLong(1);
        }
    }

    private long insertedRowid(String insert, Object[] values) throws SQLException {
        try (PreparedStatement ps = LongTermMemory.prepare(db, insert, values)) {
            ps.executeUpdate();
        }
        try (Statement s = db.createStatement(); ResultSet rs = s.executeQuery("SELECT last_insert_rowid()")) {
            return rs.getLong(1);
        }
    }

    /**
     * On PostgreSQL, where processes share the memory: the kept totals are updated by archiving and rebuilt by
     * erasing, so those transactions go one at a time (a rebuild would miss an archive that commits meanwhile).
     */
    private void lockTotals() throws SQLException {
        if (postgres) {
            try (PreparedStatement ps = LongTermMemory.prepare(db,
                    "SELECT pg_advisory_xact_lock(?, hashtext('memory totals'))", LOCKS)) {
                ps.execute();
            }
        }
    }

    private void notes(String table, long id, List<Experience.Note> notes) throws SQLException {
        for (Experience.Note n : notes) {
            update("INSERT INTO " + table + " VALUES (?, ?, ?)", id, n.simMs(), n.text());
        }
    }

    private int update(String sql, Object... args) throws SQLException {
        try (PreparedStatement ps = LongTermMemory.prepare(db, sql, args)) {
            return ps.executeUpdate();
        }
    }

    /**
     * Legs shared by several experiences (an office visit serves everyone of a room) are counted once: a leg is
     * one (shift, start, from, to), and its copies were stored with counted = 0.
     */
    List<Recall.LegDuration> legDurations(String from, String to) {
        String where = from == null ? "" : " WHERE from_place = ? AND to_place = ?";
        Object[] args = from == null ? new Object[0] : new Object[] {from, to};
        return LongTermMemory.rows(db, rs -> new Recall.LegDuration(rs.getString(1), rs.getString(2),
                rs.getDouble(3) / 1000.0, rs.getInt(4)),
                "SELECT from_place, to_place, total_ms * 1.0 / legs, legs FROM leg_totals" + where
                + " ORDER BY from_place, to_place", args);
    }

    List<Recall.AbsenceRate> absenceRates() {
        return LongTermMemory.rows(db, rs -> new Recall.AbsenceRate(rs.getString(1), rs.getInt(2),
                rs.getDouble(3), rs.getInt(4)),
                "SELECT receiver, hour_of_day, absent * 1.0 / attempts, attempts FROM absence_totals"
                + " ORDER BY receiver, hour_of_day");
    }

    /** Each receiver's last attempts: from the kept ones, or, for more than are kept, from every hand-over. */
    List<Recall.RecentHandOver> recentHandOvers(int perPerson) {
        String from = perPerson <= KEPT_RECENT ? "recent_hand_overs"
                : "(SELECT h.receiver, e.shift, h.sim_ms, h.experience_id, h.seq, h.present FROM experience_hand_overs h"
                + " JOIN experiences e ON e.id = h.experience_id) AS hand_overs";
        return LongTermMemory.rows(db, rs -> new Recall.RecentHandOver(rs.getString(1), rs.getInt(2),
                rs.getInt(3) == 1),
                "SELECT receiver, ago, present FROM (SELECT receiver, present, ROW_NUMBER() OVER (PARTITION BY"
                + " receiver ORDER BY " + LATEST_FIRST + ") AS ago FROM " + from + ") AS ranked WHERE ago <= ?"
                + " ORDER BY receiver, ago", perPerson);
    }

    List<LongTermMemory.Stored> experiences() {
        List<LongTermMemory.Stored> out = new ArrayList<>();
        for (Object[] row : LongTermMemory.rows(db, rs -> new Object[] {rs.getLong(1), rs.getString(2),
                rs.getInt(3), rs.getLong(4), rs.getString(5), rs.getString(6), rs.getString(7), rs.getString(8),
                rs.getString(9), rs.getLong(10), rs.getLong(11)},
                "SELECT id, stored_on, shift, request_id, service, requested_by, requested_for, outcome, reason,"
                + " sim_start_ms, sim_end_ms FROM experiences ORDER BY id")) {
            long id = (Long) row[0];
            List<Experience.Leg> legs = LongTermMemory.rows(db, rs -> new Experience.Leg(rs.getString(1),
                    rs.getString(2), rs.getObject(3) == null ? Double.NaN : rs.getDouble(3), rs.getDouble(4),
                    rs.getLong(5), rs.getLong(6), rs.getString(7)),
                    "SELECT from_place, to_place, planned_m, driven_m, sim_start_ms, sim_end_ms, outcome"
                    + " FROM experience_legs WHERE experience_id = ? ORDER BY seq", id);
            List<Experience.HandOver> handOvers = LongTermMemory.rows(db, rs -> new Experience.HandOver(
                    rs.getString(1), rs.getInt(2) == 1, rs.getLong(3)),
                    "SELECT receiver, present, sim_ms FROM experience_hand_overs WHERE experience_id = ? ORDER BY seq",
                    id);
            Experience e = new Experience((Integer) row[2], (Long) row[3], (String) row[4], (String) row[5],
                    (String) row[6], (String) row[7], (String) row[8], (Long) row[9], (Long) row[10], legs, handOvers,
                    notes("experience_brakes", "reason", id), notes("experience_cancellations", "by_user", id),
                    notes("experience_replans", "why", id));
            out.add(new LongTermMemory.Stored(id, (String) row[1], e));
        }
        return out;
    }

    private List<Experience.Note> notes(String table, String column, long id) {
        return LongTermMemory.rows(db, rs -> new Experience.Note(rs.getLong(1), rs.getString(2)),
                "SELECT sim_ms, " + column + " FROM " + table + " WHERE experience_id = ? ORDER BY rowid", id);
    }

    /**
     * Erases every experience that names the person anywhere (who asked, for whom, a receiver, who cancelled, or
     * a text that holds the id), and the server's journal rows about them when this is a data folder.
     */
    int forgetPerson(String person) {
        // Free text (a reason, an event) names the person as a word: see PersonMentions.
        return inTransaction(() -> {
            if (!postgres) {
                PersonMentions.register(db); // PostgreSQL's is in the database (V8__memory_on_postgresql.sql)
            }
            int n = update("DELETE FROM experiences WHERE requested_by = ? OR requested_for = ? OR mentions(reason, ?) = 1"
                    + " OR id IN (SELECT experience_id FROM experience_hand_overs WHERE receiver = ?)"
                    + " OR id IN (SELECT experience_id FROM experience_cancellations WHERE mentions(by_user, ?) = 1)"
                    + " OR id IN (SELECT experience_id FROM experience_brakes WHERE mentions(reason, ?) = 1)"
                    + " OR id IN (SELECT experience_id FROM experience_replans WHERE mentions(why, ?) = 1)",
                    person, person, person, person, person, person, person);
            if (!hasTable("requests")) {
                return n; // an in-memory memory has no journal
            }
            // The journal of kbh serve keeps requests and events too: what it says about the person goes as well.
            update("DELETE FROM events WHERE mentions(text, ?) = 1 OR request_id IN (SELECT id FROM requests"
                    + " WHERE requested_by = ? OR requested_for = ?)", person, person, person);
            update("DELETE FROM request_states WHERE mentions(reason, ?) = 1 OR request_id IN (SELECT id FROM requests"
                    + " WHERE requested_by = ? OR requested_for = ?)", person, person, person);
            update("DELETE FROM requests WHERE requested_by = ? OR requested_for = ? OR mentions(reason, ?) = 1", person,
                    person, person);
            update("DELETE FROM audit WHERE user_id = ? OR mentions(detail, ?) = 1", person, person);
            return n;
        });
    }

    private boolean hasTable(String name) {
        String sql = postgres
                ? "SELECT COUNT(*) FROM information_schema.tables WHERE table_schema = current_schema()"
                        + " AND table_name = ?"
                : "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?";
        return queryInt(sql, name) == 1;
    }

    int forgetBefore(LocalDate date) {
        return inTransaction(() -> update("DELETE FROM experiences WHERE stored_on < ?", date.toString()));
    }

    private interface Work {
        int run() throws SQLException;
    }

    private int inTransaction(Work w) {
        try {
            db.setAutoCommit(false);
            lockTotals();
            int n = w.run();
            for (String t : CHILDREN) {
                // ON DELETE CASCADE does it when foreign keys are on; this keeps a file opened without them clean too.
                update("DELETE FROM " + t + " WHERE experience_id NOT IN (SELECT id FROM experiences)");
            }
            // A shared leg whose counted copy went keeps being learned from through the first copy left.
            update("UPDATE experience_legs SET counted = 1 WHERE counted = 0 AND rowid = (SELECT MIN(o.rowid)"
                    + " FROM experience_legs o JOIN experiences eo ON eo.id = o.experience_id"
                    + " JOIN experiences el ON el.id = experience_legs.experience_id WHERE eo.shift = el.shift"
                    + " AND o.sim_start_ms = experience_legs.sim_start_ms AND o.to_place = experience_legs.to_place"
                    + " AND o.from_place " + same + " experience_legs.from_place)"
                    + " AND NOT EXISTS (SELECT 1 FROM experience_legs o"
                    + " JOIN experiences eo ON eo.id = o.experience_id JOIN experiences el"
                    + " ON el.id = experience_legs.experience_id WHERE eo.shift = el.shift AND o.counted = 1"
                    + " AND o.sim_start_ms = experience_legs.sim_start_ms AND o.to_place = experience_legs.to_place"
                    + " AND o.from_place " + same + " experience_legs.from_place)");
            for (String sql : REBUILD_TOTALS) {
                update(sql);
            }
            db.commit();
            return n;
        } catch (SQLException e) {
            rollback();
            throw new MemoryException("cannot erase from the memory (" + e.getMessage() + ")");
        } catch (RuntimeException e) {
            rollback(); // as in insert
            throw e;
        } finally {
            autoCommit();
        }
    }

    private void rollback() {
        try {
            db.rollback();
        } catch (SQLException ignored) {
            // the first failure is the one reported
        }
    }

    private void autoCommit() {
        try {
            db.setAutoCommit(true);
        } catch (SQLException ignored) {
            // the connection is broken; the next call says so
        }
    }
}
