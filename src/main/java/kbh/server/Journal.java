package kbh.server;

import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import kbh.server.store.Store;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.util.Timeline;

/**
 * The journal that loses no request: every request the Executive Supervisor
 * accepts is written to the data folder on the planner thread, before the
 * supervisor's acknowledgement (and so the API's 201) goes out; each change of
 * its state follows. After a restart the requests not yet completed, failed
 * or cancelled are handed to the new supervisor again, with their ids, once.
 * A fleet's requests are journalled at the robot that holds them: a hand-on
 * moves the row to the new robot, and one that waits for a robot is written
 * when the fleet keeps it.
 */
final class Journal {
    /** The states a client sees, in the order a request goes through them. */
    static final String ACCEPTED = "accepted";
    static final String SCHEDULED = "scheduled";
    static final String IN_SERVICE = "in_service";
    private static final List<String> STATES = List.of(ACCEPTED, SCHEDULED, IN_SERVICE);

    /** The reason on the state row a request gets when it is handed to the supervisor again after a restart. */
    static final String REPLAYED = "planned again after the server restarted";

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(Journal.class);
    private final Store store;
    private final int run;
    /** True while writes fail, so that a full disk gives one log line, not one per event. */
    private volatile boolean failing;
    /** The floor's simulated time, milliseconds: every robot of a fleet shares one clock. */
    private final java.util.function.LongSupplier simMillis;
    /** The state of every request of this run and of the replayed ones: what GET /api/requests says. */
    private final Map<Long, String> states = new ConcurrentHashMap<>();
    /** Which robot of a fleet holds each request this run, by id: only its changes are journalled. */
    private final Map<Long, String> holders = new ConcurrentHashMap<>();
    /** The requests a fleet keeps waiting for a robot that may take them: journalled, held by no robot. */
    private final Map<Long, Request> waiting = new ConcurrentHashMap<>();
    /** Requests handed to the supervisor again after a restart: their rows exist already. */
    private final Set<Long> replaying = ConcurrentHashMap.newKeySet();
    /** Requests of the last run still to hand to the supervisor again (GET /api/health's replaying). */
    private final java.util.concurrent.atomic.AtomicInteger left = new java.util.concurrent.atomic.AtomicInteger();
    /**
     * The Idempotency-Key of the request a user is posting now (issue 27, row 15), written in the same transaction
     * as the request: a user's posts are taken one at a time ({@link RobotControlUnit}), so the one request of that
     * user the intake records meanwhile is this one.
     */
    private final Map<String, Store.Idempotency> keys = new ConcurrentHashMap<>();
    /** Events go to disk off the robot's threads; a request's states never wait for them. */
    private final ExecutorService eventWriter = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "journal-events");
        t.setDaemon(true);
        return t;
    });

    /**
     * @param timeline every event to journal: a lone robot's, or a fleet's merged with its robots'
     * @param simMillis the floor's simulated time
     */
    Journal(Store store, int run, Timeline timeline, java.util.function.LongSupplier simMillis) {
        this.store = store;
        this.run = run;
        this.simMillis = simMillis;
        for (Store.RequestRow r : store.requests()) {
            states.put(r.id(), r.state());
        }
        timeline.onEvent(this::event);
    }

    /** @return the id the next new request takes: one after the largest the data folder ever gave */
    long firstNewId() {
        return store.maxRequestId() + 1;
    }

    /**
     * Journals what a robot's request manager accepts and every change after.
     *
     * @param robot its name in a fleet, or null for a lone robot
     */
    void watch(String robot, ExecutiveSupervisor es) {
        es.onRequestChange(e -> changed(robot, e));
    }

    /** Journals the requests a fleet keeps waiting for a robot, which no robot's request manager holds. */
    void watch(kbh.fleet.Fleet fleet) {
        fleet.listen(new kbh.fleet.Fleet.Listener() {
            @Override
            public void waits(Request r) {
                Journal.this.waits(r);
            }

            @Override
            public void withdrawn(long id, String by) {
                waiting.remove(id);
                store.updateState(id, "cancelled", "withdrawn by " + by + " while it waited for a robot", run,
                        simMillis.getAsLong());
                states.put(id, "cancelled");
            }

            @Override
            public void failed(long id, String why) {
                waiting.remove(id);
                tryWrite(() -> store.updateState(id, "failed", why, run, simMillis.getAsLong()));
                states.put(id, "failed");
            }
        });
    }

    /** The shared database's pool of requests (kbh serve --store): null for a data folder of this process's own. */
    private volatile kbh.server.store.RequestPool pool;
    /** Requests this robot let go (another robot holds their lease now): their local cancel is not journalled. */
    private final Set<Long> letGo = ConcurrentHashMap.newKeySet();

    /**
     * Journals this robot's requests in a pool that robot processes share: a request it takes was journalled by
     * the process that accepted it, and it ends only while the robot holds its lease.
     */
    void pooled(kbh.server.store.RequestPool pool) {
        this.pool = pool;
    }

    /** The robot gives up a request whose lease another robot holds: its cancel here is not the request's end. */
    void letGo(long id) {
        letGo.add(id);
    }

    /** @return the robot of a fleet that holds a request this run, or null (a lone robot's, or one that waits) */
    String holder(long id) {
        return holders.get(id);
    }

    /** @return the requests that wait for a robot of the fleet, by id */
    List<Request> waitingRequests() {
        return waiting.values().stream().sorted(java.util.Comparator.comparingLong(Request::id)).toList();
    }

    /** @return a request that waits for a robot of the fleet, or null */
    Request waiting(long id) {
        return waiting.get(id);
    }

    /** @return the state a client sees of a request, or null for one the journal does not have */
    String state(long id) {
        return states.get(id);
    }

    /** The user's next request, if accepted, is recorded with this key; {@link #forgetKey} once it is answered. */
    void expectKey(String user, Store.Idempotency key) {
        keys.put(user, key);
    }

    /** @return the Idempotency-Key of the request the user is posting now, or null */
    Store.Idempotency key(String user) {
        return keys.get(user);
    }

    void forgetKey(String user) {
        keys.remove(user);
    }

    /**
     * Called under the request manager's lock, on the thread that changes the request: the planner thread, or the
     * robot controller thread when its work puts a request in service.
     */
    private void changed(String robot, RequestManager.Entry e) {
        Request r = e.request();
        long sim = simMillis.getAsLong();
        if (pool != null) {
            pooledChange(robot, e, sim);
            return;
        }
        String holder = holders.get(r.id());
        if (holder != null && !holder.equals(robot) && e.status() != RequestManager.Status.ACCEPTED) {
            // A robot the fleet took it from (its give-up, after the new robot accepted it), or one whose door
            // refused a hand-on: the request's journal follows the robot that holds it, the last to accept it.
            return;
        }
        switch (e.status()) {
            case ACCEPTED -> accepted(robot, r, sim);
            case SCHEDULED, IN_SERVICE -> advance(r.id(), e.status().word(), sim);
            case CANCELLED -> { // not written, not done: the request manager undoes the cancel, the 503 says why
                store.updateState(r.id(), "cancelled", e.reason(), run, sim);
                states.put(r.id(), "cancelled");
            }
            case COMPLETED, FAILED -> {
                // The robot has done it already; a full disk must not stop the robot's thread. Not written, the
                // request is served again after a restart (at least once, never lost).
                String state = e.status().name().toLowerCase(java.util.Locale.ROOT);
                states.put(r.id(), state);
                tryWrite(() -> store.updateState(r.id(), state, e.reason(), run, sim));
            }
            case REFUSED -> {
                if (replaying.remove(r.id())) {
                    left.decrementAndGet();
                    String why = "after the restart the Policy-Base refused it: " + e.reason();
                    store.updateState(r.id(), "failed", why, run, sim);
                    states.put(r.id(), "failed");
                } // a request refused at intake never got its 201: the audit log has it
            }
            default -> throw new IllegalStateException("unknown request status " + e.status());
        }
    }

    /** A change of a request of the shared pool, at this robot (kbh serve --store). */
    private void pooledChange(String robot, RequestManager.Entry e, long sim) {
        long id = e.request().id();
        switch (e.status()) {
            case ACCEPTED -> { // before the claim's answer: a failed write undoes the accept, and the claim is let go
                if (!pool.advance(id, robot, ACCEPTED, "taken by " + robot, robot, run, sim)) {
                    throw new kbh.server.store.StoreException(robot + " no longer holds request " + id);
                }
                states.put(id, ACCEPTED);
                holders.put(id, robot);
            }
            case SCHEDULED, IN_SERVICE -> tryWrite(() -> {
                if (!pool.advance(id, robot, e.status().word(), null, null, run, sim)) {
                    LOG.warn("request {} is {} here, but {} no longer holds its lease: not recorded", id,
                            e.status().word(), robot);
                }
            });
            case COMPLETED, FAILED, CANCELLED -> {
                if (letGo.remove(id)) {
                    return; // another robot serves it now
                }
                String state = e.status().name().toLowerCase(java.util.Locale.ROOT);
                states.put(id, state);
                tryWrite(() -> {
                    if (!pool.finish(id, robot, state, e.reason(), run, sim)) {
                        LOG.warn("request {} was {} here, but {} no longer holds its lease: another robot serves"
                                + " it, and this end is not recorded", id, state, robot);
                    }
                });
            }
            case REFUSED -> { } // a request this robot's door refused when it claimed it: the claims say so
            default -> throw new IllegalStateException("unknown request status " + e.status());
        }
    }

    private void accepted(String robot, Request r, long sim) {
        if (replaying.remove(r.id())) {
            // States only move forwards: a scheduled or in-service request stays so; the restart is recorded as its
            // own row (the state it had, this run) and as the timeline's restarted event.
            store.handOn(r.id(), robot, states.getOrDefault(r.id(), ACCEPTED), REPLAYED, run, sim);
            left.decrementAndGet();
        } else if (states.containsKey(r.id())) {
            // A fleet's request taken by another robot (a hand-on), or by a robot at last (it waited for one): it
            // begins again there.
            String from = holders.get(r.id());
            store.handOn(r.id(), robot, ACCEPTED, "taken by " + robot + (from == null ? " (it waited for a robot)"
                    : " from " + from), run, sim);
            states.put(r.id(), ACCEPTED);
            waiting.remove(r.id());
        } else {
            // The audit log's line goes in the request's own transaction: one commit for both.
            store.insertRequest(row(r, ACCEPTED, null, robot), run, sim, keys.get(r.requestedBy()),
                    new Store.AuditLine(r.requestedBy(), "request", auditDetail(r)));
            states.put(r.id(), ACCEPTED);
        }
        if (robot != null) {
            holders.put(r.id(), robot);
        }
    }

    /** A fleet's request that no robot may take now: journalled before the fleet's answer, held by none. */
    private void waits(Request r) {
        long sim = simMillis.getAsLong();
        if (replaying.remove(r.id())) {
            store.handOn(r.id(), null, states.getOrDefault(r.id(), ACCEPTED), REPLAYED, run, sim);
            left.decrementAndGet();
        } else if (!states.containsKey(r.id())) {
            store.insertRequest(row(r, ACCEPTED, null, null), run, sim, keys.get(r.requestedBy()),
                    new Store.AuditLine(r.requestedBy(), "request", auditDetail(r)));
            states.put(r.id(), ACCEPTED);
        }
        holders.remove(r.id());
        waiting.put(r.id(), r);
    }

    /** @return the audit log's words for an accepted request */
    static String auditDetail(Request r) {
        return "request " + r.id() + ": " + r.service() + " for " + r.requestedFor();
    }

    /**
     * Called under the timeline's lock on the thread that records the event: queued, and written with the events
     * queued meanwhile in one transaction (at 180 requests a second, a commit per event was a third of the disk's
     * time).
     */
    private void event(Timeline.Event e) {
        unwritten.add(new Store.EventRow(e.simMillis(), e.kind().word(), e.requestId(), e.text()));
        eventWriter.execute(this::writeEvents);
    }

    private final java.util.concurrent.ConcurrentLinkedQueue<Store.EventRow> unwritten =
            new java.util.concurrent.ConcurrentLinkedQueue<>();

    /** Writes every event queued so far, in order (the event writer's thread; a later call may find none). */
    private void writeEvents() {
        List<Store.EventRow> batch = new java.util.ArrayList<>();
        for (Store.EventRow e; (e = unwritten.poll()) != null; ) {
            batch.add(e);
        }
        if (batch.isEmpty()) {
            return;
        }
        try {
            store.appendEvents(run, batch);
            failing = false;
        } catch (kbh.server.store.StoreException x) {
            // A batch refused (a busy database, a full disk): each event is tried on its own, so that one failure
            // loses what it loses alone, as when every event was its own commit.
            batch.forEach(e -> tryWrite(() -> store.appendEvent(run, e.simMs(), e.kind(), e.requestId(), e.text())));
        }
    }

    /**
     * Records that a request is scheduled or in service. States only move forwards: a request replayed after a
     * restart was scheduled or in service in the run before, and stays so when its new run schedules it again.
     */
    private void advance(long id, String to, long sim) {
        String was = states.get(id);
        if (was != null && STATES.contains(was) && STATES.indexOf(was) < STATES.indexOf(to)) {
            states.put(id, to);
            tryWrite(() -> store.updateState(id, to, null, run, sim));
        }
    }

    /**
     * Writes what the robot has done already and cannot undo (an event, a state it reached): a failed write is
     * logged once while the store keeps failing (the health check says so), and the robot's threads go on.
     */
    private void tryWrite(Runnable write) {
        try {
            write.run();
            failing = false;
        } catch (kbh.server.store.StoreException x) {
            if (!failing) {
                LOG.warn("the journal could not write to the data folder, and goes on in memory: {}", x.getMessage());
            }
            failing = true;
        }
    }

    /** @return the ids of the requests the last run left outstanding, by id: what {@link #replay} hands on */
    List<Long> outstandingAtStart() {
        List<Long> ids = store.outstanding().stream().map(Store.RequestRow::id).toList();
        left.set(ids.size());
        return ids;
    }

    /** @return how many requests of the last run are still to hand to the supervisor again */
    int replaying() {
        return left.get();
    }

    /**
     * Hands the requests that were outstanding when the server stopped to the new supervisor, in id order, one at
     * a time (the API serves meanwhile; a request posted now gets the next id after the journal's).
     */
    void replay(List<Long> ids, java.util.function.Function<RequestForm, Ack> submit) {
        java.util.Set<Long> wanted = new java.util.HashSet<>(ids);
        for (Store.RequestRow r : store.outstanding()) {
            if (!wanted.contains(r.id())) {
                continue; // posted after this start: not the last run's
            }
            replaying.add(r.id());
            Ack ack = submit.apply(asPosted(r));
            if (ack.kind() == Ack.Kind.UNAVAILABLE) { // the server stops: what is left stays for the next start
                replaying.remove(r.id());
                break;
            }
            if (replaying.remove(r.id())) { // refused before the intake could record it: say so, or it comes back
                left.decrementAndGet();
                store.updateState(r.id(), "failed", "after the restart it could not be taken again: " + ack.message(),
                        run, 0);
                states.put(r.id(), "failed");
            }
        }
        left.set(0);
    }

    /** Writes the events still queued. */
    void close() {
        eventWriter.shutdown();
        try {
            eventWriter.awaitTermination(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** @return the request of a journal's row */
    static Request request(Store.RequestRow r) {
        return new Request(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to(), item(r));
    }

    /**
     * @return the form of a journal's row as it was posted, with its id, to be taken again (after a restart, or from
     *     a shared pool): an object's from and to are the setting's to fill in (its start, the receiver's room)
     */
    static RequestForm asPosted(Store.RequestRow r) {
        Request.Item item = item(r);
        return new RequestForm(r.id(), r.requestedBy(), r.service(), r.requestedFor(), item == null ? r.from() : null,
                item == null ? r.to() : null, item);
    }

    private static Request.Item item(Store.RequestRow r) {
        return r.itemCategory() == null ? null : new Request.Item(r.itemCategory(),
                Boolean.TRUE.equals(r.itemConfidential()), Boolean.TRUE.equals(r.itemUrgent()));
    }

    static Store.RequestRow row(Request r, String state, String reason, String robot) {
        Request.Item i = r.item();
        return new Store.RequestRow(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to(),
                i == null ? null : i.category(), i == null ? null : i.confidential(), i == null ? null : i.urgent(),
                state, reason, robot);
    }
}
