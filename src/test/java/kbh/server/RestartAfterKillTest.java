package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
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
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * Nothing accepted is lost: the server runs as a child process, is killed
 * with SIGKILL while a service runs, and is started again on the same data
 * folder; every request that was outstanding is back exactly once, planned
 * again, and is served; the completed ones stay history.
 */
class RestartAfterKillTest {
    /** A kbh serve child process, its port and what it printed. */
    private static final class Child implements AutoCloseable {
        final Process process;
        final int port;
        final String secret;
        final StringBuilder output = new StringBuilder();

        Child(Path data) throws Exception {
            List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                    .toString(), "-cp", System.getProperty("java.class.path"),
                    "-Dkbh.home=" + System.getProperty("kbh.home", "."), "kbh.cli.Kbh", "serve", "--data",
                    data.toString(), "--port", "0", "--speed", "20"));
            process = new ProcessBuilder(cmd).redirectErrorStream(true).start();
            BufferedReader out = new BufferedReader(new InputStreamReader(process.getInputStream(),
                    StandardCharsets.UTF_8));
            CompletableFuture<Integer> listening = new CompletableFuture<>();
            Thread reader = new Thread(() -> {
                try {
                    String line;
                    while ((line = out.readLine()) != null) {
                        synchronized (output) {
                            output.append(line).append('\n');
                        }
                        Matcher m = Pattern.compile("listening on port (\\d+)").matcher(line);
                        if (m.find()) {
                            listening.complete(Integer.parseInt(m.group(1)));
                        }
                    }
                } catch (java.io.IOException e) {
                    // the process was killed
                }
                listening.completeExceptionally(new IllegalStateException("kbh serve ended: " + output));
            }, "child-output");
            reader.setDaemon(true);
            reader.start();
            port = listening.get(60, TimeUnit.SECONDS);
            Matcher s;
            synchronized (output) {
                s = Pattern.compile("one-time secret (\\S+)").matcher(output);
            }
            secret = s.find() ? s.group(1) : null;
        }

        @Override
        public void close() throws Exception {
            process.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
        }
    }

    /** The same HTTP helpers as the in-process server, on the child's port. */
    private static TestServer.Reply call(int port, String method, String path, String token, String body)
            throws Exception {
        var b = java.net.http.HttpRequest.newBuilder(java.net.URI.create("http://127.0.0.1:" + port + path))
                .timeout(java.time.Duration.ofSeconds(30));
        if (token != null) {
            b.header("Authorization", "Bearer " + token);
        }
        if (body != null) {
            b.header("Content-Type", "application/json"); // a log-in must say it is JSON
        }
        b.method(method, body == null ? java.net.http.HttpRequest.BodyPublishers.noBody()
                : java.net.http.HttpRequest.BodyPublishers.ofString(body));
        var resp = java.net.http.HttpClient.newHttpClient().send(b.build(),
                java.net.http.HttpResponse.BodyHandlers.ofString());
        return new TestServer.Reply(resp.statusCode(), resp.body().isEmpty() ? null
                : TestServer.JSON.readTree(resp.body()), resp.body());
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
        try (Child first = new Child(data)) {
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

        try (Child second = new Child(data)) {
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
