package kbh.server.store;

import java.sql.ResultSet;
import java.sql.SQLException;
import java.time.Instant;
import java.time.OffsetDateTime;
import java.util.Comparator;
import java.util.List;

/**
 * The outstanding requests of a PostgreSQL store as a pool that robot processes serve from (issue 25): a robot
 * claims requests nobody holds, each with a lease (its name, and until when), renews the leases while it serves
 * them, and finishes each; a lease not renewed runs out, and the request is another robot's to claim. Claims take
 * rows with {@code SELECT … FOR UPDATE SKIP LOCKED}, so robots claiming at once never wait for each other nor get
 * the same request; every time is the database's clock ({@code now()}), so the robots' clocks need not agree.
 *
 * <p>A robot's name must be one live process's: a process that restarts under the same name calls
 * {@link #release} first, since its predecessor's claims are no one's now. The pool works on the store's own
 * connection (each process, or each test thread, opens its own store).
 */
public final class RequestPool {
    /** When a lease runs out: now, by the database's clock, and the lease's length given in milliseconds. */
    private static final String UNTIL = "now() + ? * interval '1 millisecond'";

    private final Store store;

    /**
     * @throws IllegalArgumentException for a SQLite store: one process serves a data folder, and SQLite has no
     *     {@code SKIP LOCKED}
     */
    public RequestPool(Store store) {
        if (!store.onPostgresql()) {
            throw new IllegalArgumentException("the pool of requests is PostgreSQL's; " + store.where()
                    + " is a SQLite data folder, which one kbh serve serves alone");
        }
        this.store = store;
    }

    /** A claimed request and until when, by the database's clock, its lease runs unless renewed. */
    public record Claimed(Store.RequestRow request, Instant leaseUntil) {
    }

    /**
     * Claims up to {@code limit} outstanding requests that nobody holds or whose lease ran out, oldest first, each
     * with a lease of {@code leaseMillis} for the robot, in one transaction.
     *
     * @return what was claimed, by id; fewer than the limit (or none) when others hold the rest
     */
    public List<Claimed> claim(String robot, long leaseMillis, int limit) {
        return claim(robot, leaseMillis, limit, java.util.Set.of());
    }

    /**
     * As {@link #claim(String, long, int)}, passing over some requests: those the robot gave up once (another robot
     * took them over while it still ran), which its supervisor cannot take again under the same id.
     */
    public List<Claimed> claim(String robot, long leaseMillis, int limit, java.util.Set<Long> notThese) {
        // Ids are numbers: written into the statement, they need no array type that SQLite and the driver differ on.
        String except = notThese.isEmpty() ? "" : " AND id NOT IN (" + String.join(", ", notThese.stream()
                .sorted().map(String::valueOf).toList()) + ")";
        // The subquery locks the rows it picks and passes over rows other claims have locked; the outer UPDATE
        // gives them the lease before the lock is let go, at the commit of this one statement.
        String sql = "UPDATE requests SET lease_robot = ?, lease_until = " + UNTIL + " WHERE id IN (SELECT id FROM"
                + " requests WHERE state NOT IN " + Store.FINISHED + except
                + " AND (lease_until IS NULL OR lease_until <= now()) ORDER BY id LIMIT ? FOR UPDATE SKIP LOCKED)"
                + " RETURNING " + Store.REQUEST_COLUMNS + ", lease_until";
        synchronized (store) {
            List<Claimed> got = store.returning(sql, RequestPool::claimed, robot, leaseMillis, limit);
            return got.stream().sorted(Comparator.comparingLong(c -> c.request().id())).toList();
        }
    }

    private static Claimed claimed(ResultSet rs) throws SQLException {
        // By name: the request's columns come first, as many as Store.REQUEST_COLUMNS has.
        return new Claimed(Store.requestRow(rs), rs.getObject("lease_until", OffsetDateTime.class).toInstant());
    }

    /**
     * Extends by {@code leaseMillis}, from now, every lease the robot still holds. A lease that ran out is still the
     * robot's until another robot claims it: renewing it late is no harm, since no one else serves it meanwhile.
     *
     * @return the ids of the requests the robot holds, by id: one it served and finds missing was taken by another
     *     robot or cancelled, and the robot stops serving it
     */
    public List<Long> renew(String robot, long leaseMillis) {
        synchronized (store) {
            return store.returning("UPDATE requests SET lease_until = " + UNTIL + " WHERE lease_robot = ? AND state"
                    + " NOT IN " + Store.FINISHED + " RETURNING id", rs -> rs.getLong(1), leaseMillis, robot)
                    .stream().sorted().toList();
        }
    }

    /**
     * Ends a request the robot served, with its last state, only while the robot still holds its lease; the state
     * change is journalled as {@link Store#updateState} journals one, in the same statement.
     *
     * @param state completed, failed or cancelled
     * @return false when another robot took the request (its lease ran out), or it was finished or cancelled
     *     already: the robot's work on it is not recorded, so no request is finished twice
     */
    public boolean finish(long id, String robot, String state, String reason, int run, long simMs) {
        if (!List.of("completed", "failed", "cancelled").contains(state)) {
            throw new IllegalArgumentException("a request is finished completed, failed or cancelled, not " + state);
        }
        String at = Instant.now().toString(); // the journal's times are the server's, as updateState writes them
        // One statement: the state changes and its history row is written only if the lease is still this robot's.
        String sql = "WITH done AS (UPDATE requests SET state = ?, reason = ?, updated_at = ?, lease_until = NULL"
                + " WHERE id = ? AND lease_robot = ? AND state NOT IN " + Store.FINISHED + " RETURNING id)"
                + " INSERT INTO request_states(request_id, state, reason, run, sim_ms, at)"
                + " SELECT id, ?, ?, ?, ?, ? FROM done";
        synchronized (store) {
            return store.update(sql, state, reason, at, id, robot, state, reason, run, simMs, at) == 1;
        }
    }

    /**
     * Records a state the robot's work reached (taken, scheduled, in service), only while the robot holds the lease
     * and the request is not finished, in one statement as {@link #finish} does: a robot that lost the lease (a
     * stall) cannot bring back a request another robot finished.
     *
     * @param takenBy the robot, for the row's robot column when it takes the request; null to leave it
     * @return false when the robot no longer holds the lease, or the request is finished
     */
    public boolean advance(long id, String robot, String state, String reason, String takenBy, int run, long simMs) {
        String at = Instant.now().toString();
        String sql = "WITH done AS (UPDATE requests SET state = ?, reason = ?, updated_at = ?, robot = COALESCE(?,"
                + " robot) WHERE id = ? AND lease_robot = ? AND state NOT IN " + Store.FINISHED + " RETURNING id)"
                + " INSERT INTO request_states(request_id, state, reason, run, sim_ms, at)"
                + " SELECT id, ?, ?, ?, ?, ? FROM done";
        synchronized (store) {
            return store.update(sql, state, reason, at, takenBy, id, robot, state, reason, run, simMs, at) == 1;
        }
    }

    /**
     * Says where a robot stands for the fleet policy: what it holds, and from when it is free, seconds from now; and
     * what the panels of every process show of it.
     *
     * @param held a line "id|by|end place|seconds" for each request it holds, in its plan's order
     * @param view the robot as a panel shows it (JSON), or null
     */
    public void report(String robot, String stoppedWhy, String startPlace, double startSeconds, List<String> held,
            String view) {
        synchronized (store) {
            store.update("INSERT INTO fleet_robots(name, stopped_why, start_place, start_seconds, held, view, seen_at)"
                    + " VALUES (?, ?, ?, ?, ?, ?, now()) ON CONFLICT(name) DO UPDATE SET stopped_why ="
                    + " excluded.stopped_why, start_place = excluded.start_place, start_seconds = excluded.start_seconds,"
                    + " held = excluded.held, view = excluded.view, seen_at = excluded.seen_at", robot, stoppedWhy,
                    startPlace, startSeconds, String.join("\n", held), view);
        }
    }

    /** A robot as it last reported, and how many seconds ago (its times were counted from then); view may be null. */
    public record Reported(String name, String stoppedWhy, String startPlace, double startSeconds, List<String> held,
            double ageSeconds, String view) {
    }

    /** @return the robots that reported within the lease (a process that stopped renewing is gone), by name */
    public List<Reported> robots(long leaseMillis) {
        synchronized (store) {
            return store.query("SELECT name, stopped_why, start_place, start_seconds, held, EXTRACT(EPOCH FROM now() -"
                    + " seen_at), view FROM fleet_robots WHERE seen_at > now() - ? * interval '1 millisecond'"
                    + " ORDER BY name",
                    rs -> new Reported(rs.getString(1), rs.getString(2), rs.getString(3), rs.getDouble(4),
                            rs.getString(5).isEmpty() ? List.of() : List.of(rs.getString(5).split("\n")),
                            rs.getDouble(6), rs.getString(7)), leaseMillis);
        }
    }

    /** A brake or release asked of a robot at another process's panel, not yet carried out. */
    public record Asked(long seq, String command, String user) {
    }

    /** Asks a robot's process to carry out a command for a user. @return the command's number, for its answer */
    public long ask(String robot, String command, String user) {
        synchronized (store) {
            return store.query("INSERT INTO fleet_commands(robot, command, user_id, asked_at) VALUES (?, ?, ?, now())"
                    + " RETURNING seq", rs -> rs.getLong(1), robot, command, user).get(0);
        }
    }

    /** @return what was asked of the robot and not yet answered, oldest first */
    public List<Asked> asked(String robot) {
        synchronized (store) {
            return store.query("SELECT seq, command, user_id FROM fleet_commands WHERE robot = ? AND answer IS NULL"
                    + " ORDER BY seq", rs -> new Asked(rs.getLong(1), rs.getString(2), rs.getString(3)), robot);
        }
    }

    /**
     * The robot's process takes a command to carry it out, so that its asker can no longer withdraw it.
     *
     * @return false when the asker withdrew it already (it waited too long for an answer)
     */
    public boolean take(long seq) {
        synchronized (store) {
            return store.update("UPDATE fleet_commands SET answer = '' WHERE seq = ? AND answer IS NULL", seq) == 1;
        }
    }

    /**
     * The asker withdraws a command it no longer waits for. @return false when the robot's process took it already
     * (its answer follows)
     */
    public boolean withdraw(long seq) {
        synchronized (store) {
            return store.update("UPDATE fleet_commands SET answer = 'withdrawn' WHERE seq = ? AND answer IS NULL",
                    seq) == 1;
        }
    }

    /** The robot's process says what became of a command. */
    public void answer(long seq, String answer) {
        synchronized (store) {
            store.update("UPDATE fleet_commands SET answer = ? WHERE seq = ?", answer, seq);
        }
    }

    /**
     * Forgets the robot's commands answered (or withdrawn) over a minute ago: their askers read the answers within
     * seconds, and the audit log keeps who asked what.
     */
    public void forgetAnswered(String robot) {
        synchronized (store) {
            store.update("DELETE FROM fleet_commands WHERE robot = ? AND answer IS NOT NULL AND answer <> '' AND"
                    + " asked_at < now() - interval '1 minute'", robot);
        }
    }

    /** @return the answer to a command, or null while its robot's process has not carried it out */
    public String answerOf(long seq) {
        synchronized (store) {
            List<String> a = store.query("SELECT answer FROM fleet_commands WHERE seq = ?", rs -> rs.getString(1), seq);
            return a.isEmpty() || a.get(0) == null || a.get(0).isEmpty() ? null : a.get(0);
        }
    }

    /** @return the robot whose lease on the request runs now (it serves it, or it was reserved for it), or null */
    public String holder(long id) {
        synchronized (store) {
            List<String> h = store.query("SELECT lease_robot FROM requests WHERE id = ? AND lease_robot IS NOT NULL"
                    + " AND lease_until > now() AND state NOT IN " + Store.FINISHED, rs -> rs.getString(1), id);
            return h.isEmpty() ? null : h.get(0);
        }
    }

    /**
     * Withdraws a request no robot holds (no lease, or one that ran out), journalled as {@link #finish} journals.
     *
     * @return false when a robot holds it now, or it ended
     */
    public boolean cancelUnheld(long id, String reason, int run, long simMs) {
        String at = Instant.now().toString();
        String sql = "WITH done AS (UPDATE requests SET state = 'cancelled', reason = ?, updated_at = ?, lease_robot ="
                + " NULL, lease_until = NULL WHERE id = ? AND (lease_robot IS NULL OR lease_until <= now()) AND state"
                + " NOT IN " + Store.FINISHED + " RETURNING id) INSERT INTO request_states(request_id, state, reason,"
                + " run, sim_ms, at) SELECT id, 'cancelled', ?, ?, ?, ? FROM done";
        synchronized (store) {
            return store.update(sql, reason, at, id, reason, run, simMs, at) == 1;
        }
    }

    /**
     * Hands a request the robot holds to another robot at once, as the fleet policy named it: the other robot gets
     * the lease, as if it had claimed it, and takes it at its next round.
     *
     * @return false when the robot did not hold it (or it ended)
     */
    public boolean reserve(long id, String robot, String forRobot, long leaseMillis) {
        synchronized (store) {
            return store.update("UPDATE requests SET lease_robot = ?, lease_until = " + UNTIL + " WHERE id = ? AND"
                    + " lease_robot = ? AND state NOT IN " + Store.FINISHED, forRobot, leaseMillis, id, robot) == 1;
        }
    }

    /** Returns one request the robot holds to the pool at once. @return false when the robot did not hold it */
    public boolean unclaim(long id, String robot) {
        synchronized (store) {
            return store.update("UPDATE requests SET lease_robot = NULL, lease_until = NULL WHERE id = ? AND"
                    + " lease_robot = ?", id, robot) == 1;
        }
    }

    /**
     * Returns to the pool at once every unfinished request the robot holds: for a robot process that starts again
     * under its name (its predecessor died holding them) or stops cleanly.
     *
     * @return how many were returned
     */
    public int release(String robot) {
        synchronized (store) {
            return store.update("UPDATE requests SET lease_robot = NULL, lease_until = NULL WHERE lease_robot = ?"
                    + " AND state NOT IN " + Store.FINISHED, robot);
        }
    }
}
