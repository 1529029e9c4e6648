package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;
import kbh.server.store.RequestPool.Claimed;
import org.junit.jupiter.api.AutoClose;
import org.junit.jupiter.api.Test;

/**
 * The pool of requests that robot processes share, on a real PostgreSQL: each robot here is a thread with a store
 * (a connection) of its own, as each process has. Leases are short (300 ms) so that running out is quick; a test
 * waits only by polling, up to a deadline.
 */
class RequestPoolTest {
    private static final long LEASE = 300;
    private static final Duration PATIENCE = Duration.ofSeconds(10);
    @AutoClose
    private static final PostgresCluster pg = new PostgresCluster(); // one cluster a class; a database a test

    /** A new database with {@code n} accepted requests, ids 1 to n. */
    private static String withRequests(int n) {
        return TestRequests.database(pg, n);
    }

    private static List<Long> ids(List<Claimed> claimed) {
        return claimed.stream().map(c -> c.request().id()).toList();
    }

    /** Polls until the answer is not empty, or fails at the deadline. */
    private static <T> List<T> within(Duration patience, Supplier<List<T>> poll) throws InterruptedException {
        long deadline = System.nanoTime() + patience.toNanos();
        while (System.nanoTime() < deadline) {
            List<T> got = poll.get();
            if (!got.isEmpty()) {
                return got;
            }
            Thread.sleep(20);
        }
        throw new AssertionError("nothing within " + patience);
    }

    @Test
    void robotsClaimingAtOnceNeverGetTheSameRequest() throws Exception {
        String url = withRequests(200);
        int robots = 4;
        long[] started = new long[1];
        CyclicBarrier together = new CyclicBarrier(robots, () -> started[0] = System.nanoTime());
        ExecutorService threads = Executors.newFixedThreadPool(robots);
        List<Future<List<Long>>> got = new ArrayList<>();
        for (int r = 0; r < robots; r++) {
            String robot = "r" + r;
            got.add(threads.submit(() -> {
                List<Long> mine = new ArrayList<>();
                try (Store s = Store.open(url)) {
                    RequestPool pool = new RequestPool(s);
                    together.await();
                    for (List<Claimed> c = pool.claim(robot, 60_000, 2); !c.isEmpty();
                            c = pool.claim(robot, 60_000, 2)) {
                        c.forEach(x -> assertEquals(robot, leaseRobot(s, x.request().id())));
                        mine.addAll(ids(c));
                    }
                }
                return mine;
            }));
        }
        List<Long> all = new ArrayList<>();
        int claimers = 0;
        for (Future<List<Long>> f : got) {
            List<Long> mine = f.get();
            claimers += mine.isEmpty() ? 0 : 1;
            all.addAll(mine);
        }
        long ms = (System.nanoTime() - started[0]) / 1_000_000;
        threads.shutdownNow();
        System.out.println("RequestPoolTest: " + robots + " robots claimed 200 requests, 2 a claim, in " + ms + " ms");
        assertEquals(200, all.size(), "no request claimed twice");
        assertEquals(200, new HashSet<>(all).size(), "and every one claimed");
        assertTrue(claimers > 1, "the robots shared the work, they did not take turns: " + claimers);
    }

    private static String leaseRobot(Store s, long id) {
        synchronized (s) {
            return s.query("SELECT lease_robot FROM requests WHERE id = ?", rs -> rs.getString(1), id).get(0);
        }
    }

    /** Two robots, each with its own store, as two processes have. */
    private interface TwoRobots {
        void run(Store a, RequestPool ra, RequestPool rb) throws Exception;
    }

    private static void twoRobots(int requests, TwoRobots test) throws Exception {
        String url = withRequests(requests);
        try (Store a = Store.open(url); Store b = Store.open(url)) {
            test.run(a, new RequestPool(a), new RequestPool(b));
        }
    }

    @Test
    void aLeaseNotRenewedRunsOutAndAnotherRobotServesTheRequest() throws Exception {
        twoRobots(1, (a, ra, rb) -> {
            List<Claimed> first = ra.claim("r1", LEASE, 5);
            assertEquals(List.of(1L), ids(first));
            assertEquals(List.of(), rb.claim("r2", LEASE, 5), "held");
            long t0 = System.nanoTime();
            List<Claimed> taken = within(PATIENCE, () -> rb.claim("r2", LEASE, 5)); // r1 stopped renewing
            long waited = (System.nanoTime() - t0) / 1_000_000;
            assertEquals(List.of(1L), ids(taken));
            assertTrue(waited >= LEASE / 2, "not before the lease ran out: " + waited + " ms");
            assertTrue(taken.get(0).leaseUntil().isAfter(first.get(0).leaseUntil()));
            assertEquals(List.of(), ra.renew("r1", LEASE), "r1 learns at its next renewal that it lost it");
            assertFalse(ra.finish(1, "r1", "completed", null, 1, 500), "a robot whose lease was taken cannot finish");
            assertEquals("accepted", a.request(1).state());
            assertTrue(rb.finish(1, "r2", "completed", null, 1, 900));
            assertFalse(rb.finish(1, "r2", "completed", null, 1, 901), "a request is finished once");
            assertEquals("completed", a.request(1).state());
            assertEquals(List.of(), rb.claim("r2", LEASE, 5), "a finished request is nobody's to claim");
        });
    }

    @Test
    void aRenewedLeaseIsKeptAndAReleasedOneIsFreeAtOnce() throws Exception {
        twoRobots(2, (a, ra, rb) -> {
            assertEquals(List.of(1L, 2L), ids(ra.claim("r1", LEASE, 5)));
            long until = System.nanoTime() + 3 * LEASE * 1_000_000;
            while (System.nanoTime() < until) { // three leases long, renewed at a third of one
                assertEquals(List.of(1L, 2L), ra.renew("r1", LEASE));
                assertEquals(List.of(), rb.claim("r2", LEASE, 5), "a renewed lease is not taken");
                Thread.sleep(LEASE / 3);
            }
            a.updateState(2, "cancelled", "cancelled by n01", 1, 10); // a person cancels while r1 holds it
            assertEquals(List.of(1L), ra.renew("r1", LEASE), "r1 learns that request 2 is off");
            assertFalse(ra.finish(2, "r1", "completed", null, 1, 20), "a cancelled request stays cancelled");
            assertEquals(1, ra.release("r1"), "r1 starts again under its name");
            assertEquals(List.of(1L), ids(rb.claim("r2", LEASE, 5)), "free at once, not after the lease");
            assertThrows(IllegalArgumentException.class, () -> rb.finish(1, "r2", "scheduled", null, 1, 0));
        });
    }

    /**
     * A brake, release or cancel asked of another process's robot (fleet_commands): taken once by its robot, withdrawn
     * by its asker only before that, answered once, and forgotten a minute after its answer (an unanswered one stays).
     */
    @Test
    void aCommandIsTakenOrWithdrawnOnceAndForgottenAfterItsAnswer() throws Exception {
        twoRobots(1, (a, ra, rb) -> {
            long brake = rb.ask("r1", "brake", "n01");
            long cancel = rb.ask("r1", "cancel 1", "n01");
            assertEquals(List.of(brake, cancel), ra.asked("r1").stream().map(RequestPool.Asked::seq).toList());
            assertEquals(List.of(), ra.asked("r2"));
            assertTrue(rb.withdraw(cancel), "its asker stopped waiting before r1 took it");
            assertTrue(ra.take(brake));
            assertFalse(rb.withdraw(brake), "taken: its answer comes");
            assertFalse(ra.take(cancel), "withdrawn: not carried out");
            assertEquals(null, rb.answerOf(brake), "taken, not answered yet");
            ra.answer(brake, "r1: braked");
            assertEquals("r1: braked", rb.answerOf(brake));
            assertEquals(List.of(), ra.asked("r1"));
            ra.forgetAnswered("r1");
            assertEquals("r1: braked", rb.answerOf(brake), "answered just now: kept for its asker");
            long release = rb.ask("r1", "release", "n01");
            a.update("UPDATE fleet_commands SET asked_at = now() - interval '2 minutes'");
            ra.forgetAnswered("r1");
            assertEquals(List.of(release), a.query("SELECT seq FROM fleet_commands ORDER BY seq", rs -> rs.getLong(1)),
                    "the answered and the withdrawn forgotten, the unanswered kept");
        });
    }

    @Test
    void aSqliteDataFolderHasNoPool() throws Exception {
        try (Store s = Store.open(Files.createTempDirectory("kbh-no-pool"))) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new RequestPool(s));
            assertTrue(e.getMessage().startsWith("the pool of requests is PostgreSQL's;"), e.getMessage());
        }
    }

    /** What the robots of the randomized run did, shared by their threads. */
    private record Run(int n, Map<Long, AtomicInteger> finishes, Map<Long, String> finishedBy,
            Map<Long, String> orphans, Map<Long, Long> orphanedAt, Map<Long, Long> takenOverAfter, Set<String> died) {
        Run(int n) {
            this(n, new ConcurrentHashMap<>(), new ConcurrentHashMap<>(), new ConcurrentHashMap<>(),
                    new ConcurrentHashMap<>(), new ConcurrentHashMap<>(), ConcurrentHashMap.newKeySet());
        }

        /** @return true while some request has no successful finish yet */
        boolean unfinished() {
            return finishes.size() < n;
        }

        void finished(boolean finished, long id, String robot) {
            if (finished) {
                finishes.computeIfAbsent(id, k -> new AtomicInteger()).incrementAndGet();
                finishedBy.put(id, robot);
            }
        }

        void claimed(List<Long> ids) {
            long now = System.nanoTime();
            for (long id : ids) {
                Long at = orphanedAt.get(id);
                if (at != null) {
                    takenOverAfter.putIfAbsent(id, (now - at) / 1_000_000);
                }
            }
        }
    }

    /**
     * 200 requests, 4 robots; each robot may die at any point (it stops claiming, renewing and finishing, holding
     * what it claimed) and some come back later and try to finish what they held. Every request ends finished, by
     * exactly one robot's successful finish; what a robot died holding is another's within the lease and a little.
     */
    @Test
    void everyRequestIsFinishedExactlyOnceWhileRobotsDie() throws Exception {
        long seed = Long.getLong("kbh.pool.seed", System.nanoTime());
        System.out.println("RequestPoolTest seed " + seed + " (-Dkbh.pool.seed=" + seed + " repeats the choices)");
        int n = 200;
        String url = withRequests(n);
        Run run = new Run(n);
        int robots = 4;
        ExecutorService threads = Executors.newFixedThreadPool(robots);
        List<Future<?>> runs = new ArrayList<>();
        Random seeds = new Random(seed);
        for (int r = 0; r < robots; r++) {
            String robot = "r" + r;
            Random rnd = new Random(seeds.nextLong());
            // One robot always lives, so the work gets done; r0 surely dies holding requests, at its fated turn and
            // not before (dying earlier, it might hold none, and the test would have nobody's orphans to check). It
            // serves alone until then: with the others beside it, on two cores, they could finish every request
            // before r0 reached its turn (seen in a full run).
            boolean mortal = r > 0 && r < robots - 1;
            int fatedTurn = r == 0 ? 5 + rnd.nextInt(35) : -1;
            Future<?> f = threads.submit(() -> {
                serve(url, robot, rnd, mortal, fatedTurn, run);
                return null;
            });
            if (r == 0) {
                f.get();
            }
            runs.add(f);
        }
        for (Future<?> f : runs) {
            f.get();
        }
        threads.shutdownNow();
        try (Store s = Store.open(url)) {
            assertEquals(List.of(), s.outstanding(), "no request lost");
            for (long id = 1; id <= n; id++) {
                assertEquals(1, run.finishes().getOrDefault(id, new AtomicInteger()).get(), "request " + id);
            }
            run.orphans().forEach((id, dead) -> assertFalse(dead.equals(run.finishedBy().get(id)),
                    "request " + id + " was finished by another robot than " + dead + ", who died holding it"));
            assertFalse(run.orphans().isEmpty(), "r0 died holding requests");
            long slowest = run.takenOverAfter().values().stream().mapToLong(Long::longValue).max().orElse(0);
            assertTrue(slowest < 5_000, "an orphan waited " + slowest + " ms");
            System.out.println("RequestPoolTest: " + run.orphans().size() + " requests held by robots that died were"
                    + " claimed again after at most " + slowest + " ms (lease " + LEASE + " ms)");
            synchronized (s) {
                assertEquals(List.of((long) n), s.query("SELECT COUNT(*) FROM request_states WHERE state = 'completed'",
                        rs -> rs.getLong(1)), "the journal has one completion a request");
            }
        }
        System.out.println("RequestPoolTest: robots that died or stalled " + run.died());
    }

    /**
     * One robot's loop: renew, claim, finish one now and then; a mortal robot may die (for good, or a stall after
     * which it tries to finish what it held) at any turn, and one with a fated turn dies for good at the first turn
     * from then on that it holds something.
     */
    private static void serve(String url, String robot, Random rnd, boolean mortal, int fatedTurn, Run run)
            throws InterruptedException {
        try (Store s = Store.open(url)) {
            RequestPool pool = new RequestPool(s);
            List<Long> held = new ArrayList<>();
            long deadline = System.nanoTime() + PATIENCE.multipliedBy(3).toNanos();
            for (int turn = 0; run.unfinished() && System.nanoTime() < deadline; turn++) {
                boolean fated = fatedTurn >= 0 && turn >= fatedTurn && !held.isEmpty();
                if (fated || mortal && rnd.nextInt(60) == 0) {
                    run.died().add(robot);
                    if (fated || rnd.nextBoolean()) {
                        long now = System.nanoTime();
                        for (long id : held) {
                            run.orphans().put(id, robot);
                            run.orphanedAt().put(id, now);
                        }
                        return; // dead for good, holding what it claimed
                    }
                    Thread.sleep(LEASE + rnd.nextInt((int) LEASE)); // a stall: it comes back after its lease ran out
                    for (long id : held) { // and tries to finish what it held: only those nobody took may be
                        run.finished(pool.finish(id, robot, "completed", null, 1, id), id, robot);
                    }
                    held.clear();
                    continue;
                }
                List<Long> still = pool.renew(robot, LEASE);
                held.retainAll(still);
                List<Long> claimed = ids(pool.claim(robot, LEASE, 1 + rnd.nextInt(3)));
                run.claimed(claimed);
                held.addAll(claimed);
                // Past its fated turn the fated robot finishes nothing: it dies holding what it claims next.
                boolean keeps = fatedTurn >= 0 && turn >= fatedTurn;
                if (!held.isEmpty() && !keeps && rnd.nextInt(3) > 0) {
                    long id = held.remove(rnd.nextInt(held.size()));
                    run.finished(pool.finish(id, robot, "completed", null, 1, id), id, robot);
                } else if (held.isEmpty()) {
                    Thread.sleep(10); // nothing claimable now: the rest are held by others, or by the dead until
                                      // their leases run out
                }
            }
        }
    }
}
