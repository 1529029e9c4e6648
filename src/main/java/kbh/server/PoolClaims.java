package kbh.server;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import kbh.server.store.RequestPool;
import kbh.server.store.Store;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;

/**
 * A robot's side of the pool of requests that robot processes share (kbh serve --store postgresql://...): a thread
 * that renews the leases of what the robot holds, lets go of what another robot took over (its lease ran out), and
 * claims more while the robot holds few, handing each to its Executive Supervisor with its id. A process killed
 * renews nothing: its leases run out within {@link #LEASE_MS} and the other robots claim what it held.
 */
final class PoolClaims implements AutoCloseable {
    /** How long a lease runs without being renewed: how soon a dead robot's requests go to another. */
    static final long LEASE_MS = 3_000;
    /** How often the leases are renewed and more is claimed, in real time. */
    static final long EVERY_MS = 400;
    /** How many outstanding requests a robot holds at most: what it claims beyond stays in the pool for others. */
    static final int HOLDS = 3;
    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(PoolClaims.class);

    private final RequestPool pool;
    private final String robot;
    private final ExecutiveSupervisor es;
    private final Journal journal;
    private final int run;
    private final Thread thread;
    private volatile boolean stopping;

    PoolClaims(RequestPool pool, String robot, ExecutiveSupervisor es, Journal journal, int run) {
        this.pool = pool;
        this.robot = robot;
        this.es = es;
        this.journal = journal;
        this.run = run;
        this.thread = new Thread(this::loop, "pool-claims-" + robot);
        thread.setDaemon(true);
    }

    /** Returns what a robot of this name held before (a process that died) to the pool, then starts claiming. */
    void start() {
        int back = pool.release(robot);
        if (back > 0) {
            LOG.info("{} request(s) that {} held before this start went back to the pool", back, robot);
        }
        thread.start();
    }

    private void loop() {
        while (!stopping) {
            try {
                once();
            } catch (RuntimeException e) {
                // A database that does not answer now: the leases run on until the next round or run out.
                LOG.warn("the pool of requests did not answer ({}); trying again", kbh.util.Failures.describe(e));
            }
            try {
                Thread.sleep(EVERY_MS);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    /** One round: renew, let go of what was taken over, claim up to {@link #HOLDS}. */
    private void once() {
        Set<Long> held = new HashSet<>(pool.renew(robot, LEASE_MS));
        List<Request> mine = es.requests().outstanding();
        for (Request r : mine) {
            if (!held.contains(r.id())) {
                // Its lease ran out and another robot claimed it (or it was cancelled elsewhere): stop serving it.
                journal.letGo(r.id());
                es.cancelAsOperator(r.id(), "another robot serves it now (its lease here ran out)").join();
            }
        }
        int room = HOLDS - (int) mine.stream().filter(r -> held.contains(r.id())).count();
        if (room <= 0 || stopping) {
            return;
        }
        for (RequestPool.Claimed c : pool.claim(robot, LEASE_MS, room, givenUp)) {
            if (es.requests().get(c.request().id()) != null) {
                // This robot held it, let it go, and its record keeps the id: another robot must serve it.
                givenUp.add(c.request().id());
                pool.unclaim(c.request().id(), robot);
            } else {
                take(c.request());
            }
        }
    }

    /** Requests this robot let go and cannot take again under their ids: the pool leaves them to the others. */
    private final Set<Long> givenUp = java.util.concurrent.ConcurrentHashMap.newKeySet();

    /** Hands a claimed request to the supervisor, as it was posted; one its door refuses fails with the reason. */
    private void take(Store.RequestRow r) {
        Request.Item item = r.itemCategory() == null ? null : new Request.Item(r.itemCategory(),
                Boolean.TRUE.equals(r.itemConfidential()), Boolean.TRUE.equals(r.itemUrgent()));
        Ack ack = es.submit(new RequestForm(r.id(), r.requestedBy(), r.service(), r.requestedFor(),
                item == null ? r.from() : null, item == null ? r.to() : null, item)).join();
        if (!ack.accepted() && ack.kind() != Ack.Kind.UNAVAILABLE) {
            pool.finish(r.id(), robot, "failed", robot + " could not take it: " + ack.message(), run,
                    Math.round(es.robot().time() * 1000));
        }
    }

    /** Stops claiming and returns what the robot holds unfinished to the pool, for the others to serve now. */
    @Override
    public void close() {
        stopping = true;
        thread.interrupt();
        try {
            thread.join(5_000);
            pool.release(robot);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException e) {
            LOG.warn("could not return {}'s requests to the pool ({}); their leases run out", robot,
                    kbh.util.Failures.describe(e));
        }
    }
}
