package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.http.HttpRequest;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import kbh.cli.UsersCommand;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * Issue 27, "the server under attack": real parallel clients against a real server. The lock-out holds under 40
 * threads, unauthenticated failures cannot fill the disk, sessions and event streams end when the account changes
 * (through the API or kbh users on the command line), an unknown account answers as a locked one, a web page
 * cannot post a log-in, and a token alone cannot change its secret.
 */
class ServerUnderAttackTest {
    private static Path data;
    private static TestServer server;
    private static String manager;

    @BeforeAll
    static void start() throws Exception {
        data = Files.createTempDirectory("kbh-attack");
        server = new TestServer(data, "--speed", "20");
        manager = server.manager();
        for (String u : List.of("p01", "p02", "p03", "p04", "p05", "n01", "d01")) {
            TestServer.Reply r = server.post("/api/users", manager, creds(u, u + "-secret-ok"));
            assertEquals(201, r.status(), r.raw());
        }
    }

    @AfterAll
    static void stop() throws Exception {
        if (server != null) {
            server.close();
        }
    }

    private static String creds(String user, String secret) {
        return TestServer.JSON.createObjectNode().put("user", user).put("secret", secret).toString();
    }

    // ---- row 1: the lock-out under parallel guesses

    @Test
    void fortyThreadsOfFiveGuessesGetAtMostFiveCheckedThenTheLock() throws Exception {
        int threads = 40;
        int guesses = 5;
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        CountDownLatch go = new CountDownLatch(1);
        List<Future<List<Integer>>> futures = new ArrayList<>();
        for (int t = 0; t < threads; t++) {
            int thread = t;
            futures.add(pool.submit(() -> {
                go.await();
                List<Integer> statuses = new ArrayList<>();
                for (int g = 0; g < guesses; g++) {
                    statuses.add(server.post("/api/login", null, creds("p01", "guess-" + thread + "-" + g)).status());
                }
                return statuses;
            }));
        }
        go.countDown();
        Map<Integer, Integer> counts = new TreeMap<>();
        for (Future<List<Integer>> f : futures) {
            for (int s : f.get(120, TimeUnit.SECONDS)) {
                counts.merge(s, 1, Integer::sum);
            }
        }
        pool.shutdown();
        TestServer.Reply right = server.post("/api/login", null, creds("p01", "p01-secret-ok"));
        System.out.println("40 threads x 5 wrong guesses for p01: " + counts + "; then the right secret: "
                + right.status());
        assertTrue(counts.getOrDefault(401, 0) <= 5, "more than 5 wrong guesses were checked: " + counts);
        assertEquals(threads * guesses, counts.getOrDefault(401, 0) + counts.getOrDefault(429, 0),
                "every guess is 401 or 429: " + counts);
        assertEquals(429, right.status(), "the right secret works on a locked account: " + right.raw());
    }

    // ---- row 10: an unknown account answers as a locked one; a web page cannot post a log-in

    @Test
    void anUnknownUserAnswersExactlyAsALockedOne() throws Exception {
        List<String> real = new ArrayList<>();
        List<String> unknown = new ArrayList<>();
        for (int i = 0; i < 6; i++) {
            TestServer.Reply a = server.post("/api/login", null, creds("p05", "wrong-guess-" + i));
            TestServer.Reply b = server.post("/api/login", null, creds("zz7", "wrong-guess-" + i));
            real.add(a.status() + " " + a.body().path("error").asText());
            unknown.add(b.status() + " " + b.body().path("error").asText());
        }
        assertEquals(real, unknown, "an unknown user is told apart from a real one");
        assertTrue(real.get(5).startsWith("429 "), "no lock after 5 failures: " + real);
        assertFalse(real.get(5).contains("p05"), "the lock names the account: " + real.get(5));
    }

    @Test
    void aLogInThatIsNotJsonIs415AndChangesNothing() throws Exception {
        for (String type : List.of("text/plain", "application/x-www-form-urlencoded")) {
            HttpRequest r = HttpRequest.newBuilder(server.uri("/api/login")).header("Content-Type", type)
                    .POST(HttpRequest.BodyPublishers.ofString(creds("d01", "d01-secret-ok"))).build();
            TestServer.Reply reply = server.send(r);
            assertEquals(415, reply.status(), type + ": " + reply.raw());
            assertTrue(reply.body().path("error").asText().contains("application/json"), reply.raw());
        }
        assertEquals(200, server.post("/api/login", null, creds("d01", "d01-secret-ok")).status());
    }

    // ---- row 6: failed log-ins do not fill the disk

    @Test
    void failedLogInsWithHugeNamesAreAuditedBoundedAndRateLimited() throws Exception {
        int clients = 20;
        int each = 10;
        ExecutorService pool = Executors.newFixedThreadPool(clients);
        List<Future<?>> futures = new ArrayList<>();
        for (int c = 0; c < clients; c++) {
            int client = c;
            futures.add(pool.submit(() -> {
                for (int i = 0; i < each; i++) {
                    String name = "x" + client + "-" + i + "y".repeat(15_000);
                    server.post("/api/login", null, creds(name, "not-a-secret"));
                }
                return null;
            }));
        }
        for (Future<?> f : futures) {
            f.get(120, TimeUnit.SECONDS);
        }
        pool.shutdown();
        long rows = 0;
        long bytes = 0;
        for (JsonNode a : server.get("/api/audit?last=10000", manager).body()) {
            if (a.path("action").asText().equals("login") && a.path("outcome").asText().equals("refused")) {
                rows++;
                bytes += a.path("user").asText().length() + a.path("detail").asText().length();
            }
        }
        System.out.println(clients * each + " failed log-ins with 15 KB names: " + rows + " audit lines, " + bytes
                + " bytes of user and detail");
        assertTrue(rows <= 40, "the audit of failed log-ins is not rate-limited: " + rows + " lines");
        assertTrue(bytes <= 40 * 300, "the audit stores what strangers send: " + bytes + " bytes");
    }

    // ---- row 4: kbh users on the command line ends sessions at once

    /** Runs kbh users on the server's data folder, as an operator would beside the running server. */
    private static String users(String stdin, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PrintStream ps = new PrintStream(out, true, StandardCharsets.UTF_8);
        String[] all = new String[args.length + 2];
        System.arraycopy(args, 0, all, 0, args.length);
        all[args.length] = "--data";
        all[args.length + 1] = data.toString();
        java.io.InputStream in = System.in;
        PrintStream was = System.out;
        try {
            // the subcommands take System.in and System.out when they are made
            System.setIn(new ByteArrayInputStream(stdin.getBytes(StandardCharsets.UTF_8)));
            System.setOut(ps);
            int code = new CommandLine(new UsersCommand()).execute(all);
            assertEquals(0, code, out.toString(StandardCharsets.UTF_8));
        } finally {
            System.setIn(in);
            System.setOut(was);
        }
        return out.toString(StandardCharsets.UTF_8);
    }

    private static String medicine(String patient, String ward) {
        return "{\"service\":\"deliverMedicine\",\"for\":\"" + patient + "\",\"from\":\"nursesRoom\",\"to\":\""
                + ward + "\"}";
    }

    @Test
    void passwdAndRemoveOnTheCommandLineEndTheServersSessionsAtOnce() throws Exception {
        String nurse = server.login("n01", "n01-secret-ok");
        assertEquals(201, server.post("/api/requests", nurse, medicine("p02", "femaleWard")).status());
        users("n01-secret-new\n", "passwd", "n01", "--stdin");
        TestServer.Reply after = server.post("/api/requests", nurse, medicine("p04", "maleWard"));
        assertEquals(401, after.status(), "the old token outlived kbh users passwd: " + after.raw());
        assertEquals(200, server.post("/api/login", null, creds("n01", "n01-secret-new")).status());

        String doctor = server.login("d01", "d01-secret-ok");
        assertEquals(200, server.get("/api/me", doctor).status());
        users("", "remove", "d01");
        TestServer.Reply gone = server.get("/api/me", doctor);
        assertEquals(401, gone.status(), "the token outlived kbh users remove: " + gone.raw());
    }

    // ---- row 7: an event stream ends when its session does

    @Test
    void anEventStreamEndsAtLogoutSecretChangeAndRemoval() throws Exception {
        String p02 = server.login("p02", "p02-secret-ok");
        try (EventStreamClient stream = new EventStreamClient(server, p02).awaitConnected()) {
            assertEquals(204, server.post("/api/logout", p02, null).status());
            stream.ended.get(10, TimeUnit.SECONDS);
        }
        String p03 = server.login("p03", "p03-secret-ok");
        try (EventStreamClient stream = new EventStreamClient(server, p03).awaitConnected()) {
            assertEquals(204, server.put("/api/users/p03/secret", manager, "{\"secret\":\"p03-secret-new\"}")
                    .status());
            stream.ended.get(10, TimeUnit.SECONDS);
        }
        String p03again = server.login("p03", "p03-secret-new");
        try (EventStreamClient stream = new EventStreamClient(server, p03again).awaitConnected()) {
            assertEquals(204, server.delete("/api/users/p03", manager).status());
            stream.ended.get(10, TimeUnit.SECONDS);
        }
    }

    // ---- row 11: one's own secret needs the current one; common secrets are refused

    @Test
    void ownSecretNeedsTheCurrentOneAndCommonSecretsAreRefused() throws Exception {
        String p04 = server.login("p04", "p04-secret-ok");
        TestServer.Reply without = server.put("/api/users/p04/secret", p04, "{\"secret\":\"p04-secret-new\"}");
        assertEquals(400, without.status(), "a token alone changed its secret: " + without.raw());
        TestServer.Reply wrong = server.put("/api/users/p04/secret", p04,
                "{\"secret\":\"p04-secret-new\",\"current\":\"not-it-at-all\"}");
        assertEquals(403, wrong.status(), wrong.raw());
        for (String common : List.of("password", "12345678", "Password1", "iloveyou")) {
            TestServer.Reply r = server.put("/api/users/p04/secret", manager, "{\"secret\":\"" + common + "\"}");
            assertEquals(400, r.status(), common + " was accepted: " + r.raw());
            assertTrue(r.body().path("error").asText().contains("common"), r.raw());
        }
        TestServer.Reply ok = server.put("/api/users/p04/secret", p04,
                "{\"secret\":\"p04-secret-new\",\"current\":\"p04-secret-ok\"}");
        assertEquals(204, ok.status(), ok.raw());
        assertNotEquals(200, server.post("/api/login", null, creds("p04", "p04-secret-ok")).status());
        assertEquals(200, server.post("/api/login", null, creds("p04", "p04-secret-new")).status());
    }
}
