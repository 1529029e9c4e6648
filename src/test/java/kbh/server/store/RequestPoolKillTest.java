package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import kbh.server.store.RequestPool.Claimed;
import org.junit.jupiter.api.Test;

/**
 * Issue 25's check on the storage layer: a robot process that holds requests is killed with SIGKILL, and another
 * robot serves them once their leases run out, each once.
 */
class RequestPoolKillTest {
    /**
     * Longer than RequestPoolTest's: r1 renews from another JVM, and a machine busy with other tests may stall it
     * for a few hundred milliseconds; the issue asks for the requests back within 5 s.
     */
    private static final long LEASE = 1000;

    @Test
    void whatAKilledProcessHeldIsServedByAnotherRobotWhenItsLeasesRunOut() throws Exception {
        try (PostgresCluster pg = new PostgresCluster()) {
            String url = TestRequests.database(pg, 3);
            try (Store store = Store.open(url)) {
                Process r1 = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                        "-cp", System.getProperty("java.class.path"), PoolRobotProcess.class.getName(), url, "r1",
                        String.valueOf(LEASE)).redirectErrorStream(true).start();
                try {
                    BufferedReader out = new BufferedReader(new InputStreamReader(r1.getInputStream(),
                            StandardCharsets.UTF_8));
                    String line;
                    do {
                        line = out.readLine(); // the JVM's and Flyway's log lines come first
                    } while (line != null && !line.startsWith("claimed "));
                    assertEquals("claimed 1,2,3", line);
                    RequestPool r2 = new RequestPool(store);
                    long renewed = System.nanoTime() + 2 * LEASE * 1_000_000;
                    while (System.nanoTime() < renewed) { // two leases long: r1 renews, so r2 gets nothing
                        assertEquals(List.of(), r2.claim("r2", LEASE, 10), "r1 is alive and renewing");
                        Thread.sleep(50);
                    }
                    r1.destroyForcibly(); // SIGKILL: r1 frees nothing
                    assertTrue(r1.waitFor(10, TimeUnit.SECONDS));
                    long killed = System.nanoTime();
                    List<Long> taken = new ArrayList<>();
                    while (taken.size() < 3 && System.nanoTime() - killed < 5_000_000_000L) {
                        for (Claimed c : r2.claim("r2", LEASE, 10)) {
                            taken.add(c.request().id());
                        }
                        Thread.sleep(20);
                    }
                    long after = (System.nanoTime() - killed) / 1_000_000;
                    assertEquals(List.of(1L, 2L, 3L), taken.stream().sorted().toList(), "within 5 s: " + after + " ms");
                    System.out.println("RequestPoolKillTest: r1's requests were r2's " + after + " ms after SIGKILL"
                            + " (lease " + LEASE + " ms)");
                    for (long id : taken) {
                        assertTrue(r2.finish(id, "r2", "completed", null, 1, 0));
                    }
                    assertEquals(List.of(), store.outstanding());
                } finally {
                    r1.destroyForcibly();
                }
            }
        }
    }
}
