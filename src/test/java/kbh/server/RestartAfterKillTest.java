package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * Nothing accepted is lost: the server runs as a child process, is killed
 * with SIGKILL while a service runs, and is started again on the same data
 * folder; every request that was outstanding is back exactly once, planned
 * again, and is served; the completed ones stay history.
 */
class RestartAfterKillTest {
    private static ServeChild child(Path data) throws Exception {
        return new ServeChild(List.of("--data", data.toString(), "--port", "0", "--speed", "20"));
    }

    private static TestServer.Reply call(int port, String method, String path, String token, String body)
            throws Exception {
        return ServeChild.call(port, method, path, token, body);
    }

    private static String login(int port, String user, String secret) throws Exception {
        TestServer.Reply r = call(port, "POST", "/api/login", null, "{\"user\":\"" + user + "\",\"secret\":\""
                + secret + "\"}");
        assertEquals(200, r.status(), r.raw());
        return r.body().get("token").asText();
    }

    private static Map<Long, String> states(int port, String token) throws Exception {
        Map<Long, String> out = new HashMap<>();
        for (JsonNode q : call(port, "GET", "/api/requests", token, null).body()) {
            assertTrue(out.put(q.get("id").asLong(), q.get("state").asText()) == null, "request listed twice: " + q);
        }
        return out;
    }

    private static List<Long> journalIds(Path data, String sql) throws Exception {
        return JournalRows.column(data, sql).stream().map(Long::valueOf).toList();
    }

    @Test
    void everyOutstandingRequestIsBackExactlyOnceAfterSigkill() throws Exception {
        Path data = Files.createTempDirectory("kbh-restart-test");
        List<Long> ids = new ArrayList<>();
        Set<Long> outstandingAtKill = new HashSet<>();
        try (ServeChild first = child(data)) {
            String manager = login(first.port, "manager", first.secret);
            assertEquals(201, call(first.port, "POST", "/api/users", manager,
                    "{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}").status());
            String nurse = login(first.port, "n01", "nurse-secret-1");
            String[][] asked = {{"deliverMedicine", "p02", "nursesRoom", "femaleWard"},
                {"provideInfo", "p03", "femaleWard", "maleWard"}, {"deliverMedicine", "p04", "nursesRoom", "maleWard"},
                {"guidePatient", "p01", "receptionRoom", "intensiveCareUnit"}};
            for (String[] a : asked) {
                TestServer.Reply r = call(first.port, "POST", "/api/requests", nurse, "{\"service\":\"" + a[0]
                        + "\",\"for\":\"" + a[1] + "\",\"from\":\"" + a[2] + "\",\"to\":\"" + a[3] + "\"}");
                assertEquals(201, r.status(), r.raw());
                ids.add(r.body().get("id").asLong());
            }
            assertEquals(200, call(first.port, "POST", "/api/robot/start", nurse, null).status());
            // Kill it while the robot serves a request: wait until one is in service.
            long deadline = System.currentTimeMillis() + 60_000;
            while (!states(first.port, nurse).containsValue("in_service")) {
                assertTrue(System.currentTimeMillis() < deadline, "no request went into service");
                Thread.sleep(50);
            }
            first.process.destroyForcibly(); // SIGKILL: no shutdown hook runs
            assertTrue(first.process.waitFor(10, TimeUnit.SECONDS));
        }
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"));
                ResultSet rs = c.createStatement().executeQuery("SELECT id FROM requests"
                        + " WHERE state NOT IN ('completed', 'failed', 'cancelled')")) {
            while (rs.next()) {
                outstandingAtKill.add(rs.getLong(1));
            }
        }
        assertTrue(!outstandingAtKill.isEmpty(), "the kill came too late: nothing was outstanding");

        try (ServeChild second = child(data)) {
            assertEquals(null, second.secret, "a second start must not make another manager");
            String nurse = login(second.port, "n01", "nurse-secret-1");
            // The last run's requests are planned again in the background: wait until health says it is over.
            long replayEnd = System.currentTimeMillis() + 60_000;
            while (call(second.port, "GET", "/api/health", null, null).body().get("replaying").asInt() > 0) {
                assertTrue(System.currentTimeMillis() < replayEnd, "the replay did not end");
                Thread.sleep(50);
            }
            Map<Long, String> after = states(second.port, nurse);
            assertEquals(new HashSet<>(ids), after.keySet(), "every accepted request is listed once");
            // The restarted robot serves at once, so the states now may be ahead of the replay; the journal's
            // history (which run wrote which state) says what the replay did, whatever the timing.
            assertEquals(outstandingAtKill, new HashSet<>(journalIds(data, "SELECT request_id FROM request_states"
                    + " WHERE run = 2 AND reason = 'planned again after the server restarted'")),
                    "exactly the outstanding requests are planned again");
            for (long id : ids) {
                List<Long> completedInRun1 = journalIds(data, "SELECT request_id FROM request_states WHERE run = 1"
                        + " AND state = 'completed' AND request_id = " + id);
                assertEquals(!outstandingAtKill.contains(id), !completedInRun1.isEmpty(), id + " completed in run 1");
            }
            // The robot says it restarted, and serves them all, each once.
            long deadline = System.currentTimeMillis() + 120_000;
            while (!states(second.port, nurse).values().stream().allMatch(s -> s.equals("completed"))) {
                assertTrue(System.currentTimeMillis() < deadline, "not all served: " + states(second.port, nurse));
                Thread.sleep(200);
            }
            TestServer.Reply next = call(second.port, "POST", "/api/requests", nurse,
                    "{\"service\":\"provideInfo\",\"for\":\"p05\",\"from\":\"femaleWard\",\"to\":\"maleWard\"}");
            assertEquals(ids.get(ids.size() - 1) + 1, next.body().get("id").asLong(), "ids go on after the journal's");
        }
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"))) {
            try (ResultSet rs = c.createStatement().executeQuery("SELECT text FROM events WHERE kind = 'restarted'")) {
                assertTrue(rs.next(), "no restarted event");
                assertTrue(rs.getString(1).contains("starts again from its start point"), rs.getString(1));
            }
            for (long id : outstandingAtKill) {
                try (ResultSet rs = c.createStatement().executeQuery("SELECT COUNT(*) FROM events WHERE run = 2 AND"
                        + " kind = 'service_completed' AND request_id = " + id)) {
                    assertEquals(1, rs.getInt(1), "request " + id + " completed other than once after the restart");
                }
            }
        }
    }
}
