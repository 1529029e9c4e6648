package kbh.server;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import kbh.planner.FleetPolicy;
import kbh.server.store.RequestPool;
import kbh.server.store.Store;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;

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
    private final PoolFleet fleet;
    private final Store store;
    private final String robot;
    private final ExecutiveSupervisor es;
    private final Journal journal;
    private final int run;
    private final Thread thread;
    private final Panel panel;
    /** How many rounds between two clean-ups of this robot's answered commands (about a minute). */
    private static final int FORGET_EVERY = 150;
    private int rounds;
    private volatile boolean stopping;
    /** The fleet's robots as they last reported, this one too: what this process's panels show of the others. */
    private volatile List<RequestPool.Reported> seen = List.of();

    /** What a panel of any process shows of this robot, and does to it. */
    interface Panel {
        /** @return the robot as a panel shows it, with everything it does (the reader hides what a user may not see) */
        String view();

        /**
         * Carries out a brake, a release or a cancel ("cancel ID") asked at another process's panel, as that user.
         *
         * @return the answer
         */
        String carryOut(String command, String user);
    }

    PoolClaims(RequestPool pool, PoolFleet fleet, Store store, String robot, ExecutiveSupervisor es, Journal journal,
            int run, Panel panel) {
        this.panel = panel;
        this.pool = pool;
        this.fleet = fleet;
        this.store = store;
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

    /**
     * One round: renew the leases, let go of what was taken over, say where the robot stands; braked, hand on what
     * it has not begun; else take what another process's fleet policy reserved for it, then claim up to
     * {@link #HOLDS} of what it may carry.
     */
    private void once() {
        for (RequestPool.Asked a : pool.asked(robot)) {
            // First, so that a brake asked elsewhere is this round's: what the robot holds is handed on below.
            if (!pool.take(a.seq())) {
                continue; // its asker stopped waiting and withdrew it
            }
            String answer;
            try {
                answer = panel.carryOut(a.command(), a.user());
            } catch (RuntimeException e) {
                answer = robot + ": not done (" + kbh.util.Failures.describe(e) + ")";
            }
            pool.answer(a.seq(), answer);
        }
        if (++rounds % FORGET_EVERY == 0) {
            pool.forgetAnswered(robot);
        }
        Set<Long> held = new HashSet<>(pool.renew(robot, LEASE_MS));
        List<RequestPool.Reported> fleetNow = pool.robots(LEASE_MS);
        seen = fleetNow;
        List<Request> mine = es.requests().outstanding();
        for (Request r : mine) {
            if (!held.contains(r.id())) {
                // Its lease ran out and another robot claimed it (or it was cancelled elsewhere): stop serving it.
                giveUp(r, "another robot serves it now (its lease here ran out)");
            }
        }
        String stoppedWhy = es.state() == kbh.supervisor.SupervisorState.BRAKED ? "braked" : null;
        if (stoppedWhy != null) {
            // As one process's fleet does at a stop: what another robot in service may carry goes back to the pool
            // (and the request under way where under_way_when_stopped/2 says so); the rest stays with this robot
            // until it is released.
            List<String> others = fleetNow.stream().filter(o -> !o.name().equals(robot)
                    && o.stoppedWhy() == null).map(RequestPool.Reported::name).toList();
            for (Request r : mine) {
                boolean underWay = es.requests().entry(r.id()).status() == kbh.supervisor.RequestManager.Status.IN_SERVICE;
                if (held.contains(r.id()) && (!underWay || fleet.handsOnWhenStopped(r))
                        && others.stream().anyMatch(o -> fleet.mayCarry(o, r))) {
                    handOn(r, stoppedWhy);
                }
            }
        }
        fleet.report(robot, stoppedWhy, panel.view());
        if (stoppedWhy != null || stopping) {
            return; // a braked robot claims nothing
        }
        for (long id : held) {
            if (pending.contains(id)) {
                continue; // being handed to the supervisor now
            }
            Store.RequestRow reserved = es.requests().get(id) == null ? store.request(id) : null;
            if (reserved != null) { // the fleet policy named this robot when another process took it in
                take(reserved);
            } else if (!es.requests().isOutstanding(id)) {
                // Leased here but not served here (a hand-over to the supervisor failed, or it ended here while
                // the database did not record it): back to the pool, so that no lease is renewed for nothing.
                pool.unclaim(id, robot);
            }
        }
        int room = HOLDS - pending.size()
                - (int) es.requests().outstanding().stream().filter(r -> held.contains(r.id())).count();
        if (room <= 0) {
            return;
        }
        Set<Long> passOver = new HashSet<>(givenUp);
        passOver.addAll(cannotCarry);
        for (RequestPool.Claimed c : pool.claim(robot, LEASE_MS, room, passOver)) {
            Store.RequestRow r = c.request();
            if (es.requests().get(r.id()) != null || pending.contains(r.id())) {
                // This robot held it, let it go, and its record keeps the id: another robot must serve it.
                givenUp.add(r.id());
                pool.unclaim(r.id(), robot);
            } else if (!fleet.mayCarry(robot, Journal.request(r))) {
                cannotCarry.add(r.id()); // the fleet policy's equipment: medicine only in a locked drawer
                pool.unclaim(r.id(), robot);
            } else if (!namedElsewhere(Journal.request(r))) {
                take(r);
            }
        }
    }

    /**
     * Hands a request this braked robot holds to the robot the fleet policy names, with every robot as it last
     * reported (this one stopped), as one process's fleet re-decides at a stop; the policy's words are the request's
     * reason. Where the policy names none (or cannot answer), back to the pool, for any robot that may carry it.
     */
    private void handOn(Request r, String stoppedWhy) {
        FleetPolicy.Decision d = null;
        try {
            fleet.report(robot, stoppedWhy, panel.view()); // the policy weighs this robot stopped
            d = fleet.decide(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to());
        } catch (RuntimeException e) {
            LOG.warn("the fleet policy did not answer for request {} ({}); it goes back to the pool", r.id(),
                    kbh.util.Failures.describe(e));
        }
        giveUp(r, "handed on: " + robot + " is braked");
        if (!reservedFor(r.id(), d)) {
            pool.unclaim(r.id(), robot);
        }
    }

    /**
     * A request claimed from the pool (a dead process's, whose lease ran out, or one that no robot could take when it
     * came): the fleet policy decides it again with every robot as it last reported, and one it gives another robot
     * is reserved for that robot, with the policy's words.
     *
     * @return true when it went to another robot; false when this robot is to take it (it was named, or the policy
     *     did not answer)
     */
    private boolean namedElsewhere(Request r) {
        FleetPolicy.Decision d;
        try {
            d = fleet.decide(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to());
        } catch (RuntimeException e) {
            return false; // the claim stands: a robot that may carry it serves it
        }
        return reservedFor(r.id(), d);
    }

    /**
     * Gives the robot the policy named (another than this one) the lease of a request this robot holds, with the
     * policy's words as its state, accepted again: that robot takes it at its next round.
     *
     * @return false when the decision names no other robot, or this robot no longer holds the request
     */
    private boolean reservedFor(long id, FleetPolicy.Decision d) {
        long simMs = Math.round(es.robot().time() * 1000);
        return d != null && d.robot() != null && !d.robot().equals(robot)
                && pool.advance(id, robot, Journal.ACCEPTED, d.words(), null, run, simMs)
                && pool.reserve(id, robot, d.robot(), LEASE_MS);
    }

    /** This robot stops serving a request another robot serves now; its cancel here is not the request's end. */
    private void giveUp(Request r, String why) {
        journal.letGo(r.id());
        es.cancelAsOperator(r.id(), why); // not waited for, as a hand-over is not: the leases come first
    }

    /** Requests this robot may not carry (fleet_policy:may_carry/2): the pool leaves them to the others. */
    private final Set<Long> cannotCarry = java.util.concurrent.ConcurrentHashMap.newKeySet();


    /** Requests this robot let go and cannot take again under their ids: the pool leaves them to the others. */
    private final Set<Long> givenUp = java.util.concurrent.ConcurrentHashMap.newKeySet();

    /**
     * Hands a claimed request to the supervisor, as it was posted, weighed with the pool's other outstanding
     * requests as at intake; one its door refuses fails with the reason; one it could not be handed goes back.
     */
    private void take(Store.RequestRow r) {
        List<Request> others = othersInPool(store, es, r.id());
        // Not waited for: a plan that takes long must not keep this thread from renewing the leases.
        pending.add(r.id());
        es.submit(Journal.asPosted(r), others).whenComplete((ack, e) -> {
                    try {
                        if (e != null) {
                            pool.unclaim(r.id(), robot); // not taken (the journal could not write it): the pool keeps it
                            LOG.warn("{} could not take request {} ({}); it goes back to the pool", robot, r.id(),
                                    kbh.util.Failures.describe(e));
                        } else if (!ack.accepted() && ack.kind() != Ack.Kind.UNAVAILABLE) {
                            pool.finish(r.id(), robot, "failed", robot + " could not take it: " + ack.message(), run,
                                    Math.round(es.robot().time() * 1000));
                        }
                    } catch (RuntimeException x) {
                        LOG.warn("the pool did not answer for request {} ({}); its lease runs out", r.id(),
                                kbh.util.Failures.describe(x));
                    } finally {
                        pending.remove(r.id());
                    }
                });
    }

    /**
     * @return the pool's outstanding requests that this robot's supervisor does not hold (its door weighs its own)
     *     but the one of this id: what a request is weighed against besides them
     */
    static List<Request> othersInPool(Store store, ExecutiveSupervisor es, long except) {
        Set<Long> here = new HashSet<>();
        es.requests().outstanding().forEach(x -> here.add(x.id()));
        return store.outstanding().stream().filter(x -> x.id() != except && !here.contains(x.id()))
                .map(Journal::request).toList();
    }

    /** @return the other robots of the fleet as they last reported (within the lease), by name */
    List<RequestPool.Reported> others() {
        return seen.stream().filter(r -> !r.name().equals(robot)).toList();
    }

    /** Claimed requests being handed to the supervisor now (its planner thread answers later). */
    private final Set<Long> pending = java.util.concurrent.ConcurrentHashMap.newKeySet();

    /** Stops renewing and claiming (the robot may still finish the work under way; its leases run on a while). */
    @Override
    public void close() {
        stopping = true;
        thread.interrupt();
        try {
            thread.join(5_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /**
     * Returns what the robot holds unfinished to the pool, for the others to serve now: once the robot has stopped,
     * so that no request is served here and there at once.
     */
    void release() {
        try {
            pool.release(robot);
        } catch (RuntimeException e) {
            LOG.warn("could not return {}'s requests to the pool ({}); their leases run out", robot,
                    kbh.util.Failures.describe(e));
        }
    }
}
