package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;

/**
 * Issue 27, row 12: a restart with a backlog of outstanding requests. The API and the brake answer before the
 * backlog is planned again, and no request's state moves backwards in the journal over the restart.
 */
class RestartBacklogTest {
    static final int BACKLOG = 160;
    private static final String[] PLACES = {"nursesRoom", "femaleWard", "maleWard", "receptionRoom",
        "intensiveCareUnit"};
    private static final String[] PATIENTS = {"p01", "p02", "p03", "p04", "p05"};
    /** The order a request's states go through; the three ends share the last place. */
    private static final Map<String, Integer> RANK = Map.of("accepted", 0, "scheduled", 1, "in_service", 2,
            "completed", 3, "failed", 3, "cancelled", 3);

    @Test
    void theApiAndTheBrakeAnswerWhileTheBacklogIsPlannedAgainAndNoStateMovesBackwards() throws Exception {
        Path data = Files.createTempDirectory("kbh-backlog-test");
        try (TestServer first = new TestServer(data, "--speed", "20")) {
            String manager = first.manager();
            List<String> nurses = new ArrayList<>();
            for (String n : List.of("n01", "d01")) {
                nurses.add(first.addAndLogin(manager, n, n + "-secret-1"));
            }
            ExecutorService clients = Executors.newFixedThreadPool(4);
            try {
                List<Future<TestServer.Reply>> posted = new ArrayList<>();
                for (int i = 0; i < BACKLOG; i++) {
                    String token = nurses.get(i % nurses.size());
                    // Distinct requests: the Policy-Base refuses an exact duplicate.
                    String body = TestServer.JSON.createObjectNode().put("service", "provideInfo")
                            .put("for", PATIENTS[i % 5]).put("from", PLACES[(i / 5) % 5])
                            .put("to", PLACES[(i / 25 + 1 + (i / 5) % 5) % 5]).toString();
                    posted.add(clients.submit(() -> first.post("/api/requests", token, body)));
                }
                int accepted = 0;
                for (Future<TestServer.Reply> f : posted) {
                    accepted += f.get().status() == 201 ? 1 : 0;
                }
                assertTrue(accepted > BACKLOG / 2, accepted + " of " + BACKLOG + " accepted");
            } finally {
                clients.shutdownNow();
            }
            // Some are scheduled and one in service when the server stops: those must not go back to accepted.
            assertEquals(200, first.post("/api/robot/start", nurses.get(0), null).status());
            long deadline = System.currentTimeMillis() + 60_000;
            while (count(data, "SELECT COUNT(*) FROM requests WHERE state = 'in_service'") == 0) {
                assertTrue(System.currentTimeMillis() < deadline, "no request went into service");
                Thread.sleep(50);
            }
        }
        int outstanding = count(data, "SELECT COUNT(*) FROM requests WHERE state NOT IN ('completed', 'failed',"
                + " 'cancelled')");
        long started = System.nanoTime();
        try (TestServer second = new TestServer(data, "--speed", "20")) {
            long listeningMs = (System.nanoTime() - started) / 1_000_000;
            TestServer.Reply health = second.get("/api/health", null);
            String nurse = second.login("n01", "n01-secret-1");
            TestServer.Reply brake = second.post("/api/robot/brake", nurse, null);
            int stillToPlan = second.get("/api/health", null).body().get("replaying").asInt();
            assertEquals(200, health.status(), health.raw());
            assertEquals(200, brake.status(), brake.raw());
            assertTrue(health.body().get("replaying").asInt() > 0 && stillToPlan > 0, "the API answered only after"
                    + " the replay: " + health.raw());
            long deadline = System.currentTimeMillis() + 180_000;
            while (second.get("/api/health", null).body().get("replaying").asInt() > 0) {
                assertTrue(System.currentTimeMillis() < deadline, "the replay did not end");
                Thread.sleep(100);
            }
            long replayMs = (System.nanoTime() - started) / 1_000_000;
            System.out.println("RestartBacklogTest: " + outstanding + " outstanding; listening after " + listeningMs
                    + " ms, health and brake answered with " + stillToPlan + " still to plan; replay over after "
                    + replayMs + " ms");
        }
        assertEquals(outstanding, count(data, "SELECT COUNT(*) FROM request_states WHERE run = 2 AND reason = '"
                + Journal.REPLAYED + "'"), "each outstanding request gets one restart row");
        List<String> backwards = new ArrayList<>();
        Map<Long, String> last = new HashMap<>();
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"));
                ResultSet rs = c.createStatement().executeQuery("SELECT request_id, state, run FROM request_states"
                        + " ORDER BY seq")) {
            while (rs.next()) {
                String was = last.put(rs.getLong(1), rs.getString(2));
                if (was != null && RANK.get(rs.getString(2)) < RANK.get(was)) {
                    backwards.add(rs.getLong(1) + ": " + was + " -> " + rs.getString(2) + " (run " + rs.getInt(3) + ")");
                }
            }
        }
        assertEquals(List.of(), backwards, "no state moves backwards");
    }

    private static int count(Path data, String sql) throws Exception {
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"));
                ResultSet rs = c.createStatement().executeQuery(sql)) {
            return rs.getInt(1);
        }
    }
}
