package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.net.Socket;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Issue 27's HTTP rows against the real server: what every answer holds to (security headers, JSON sentences even
 * where Jetty answers itself, 405, HEAD, the Host check), the door's reading of a form's words, the public brake
 * event, an abandoned body and the bounded thread pool.
 */
class HttpHardeningTest {
    private static TestServer server;
    private static String nurse;
    private static String patient;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-http-hardening"), "--speed", "20");
        String manager = server.manager();
        nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
        patient = server.addAndLogin(manager, "p02", "patient-secret-2");
    }

    @AfterAll
    static void stop() throws Exception {
        server.close();
    }

    /** A raw HTTP/1.1 exchange, for what the JDK's client will not send (a Host, a huge line, a cut body). */
    private static String raw(String request) throws IOException {
        try (Socket s = new Socket("127.0.0.1", server.port)) {
            s.setSoTimeout(10_000);
            s.getOutputStream().write(request.getBytes(StandardCharsets.ISO_8859_1));
            s.shutdownOutput(); // the server reads the end of the request, then answers and closes
            return new String(s.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    private static String get(String path, String host) throws IOException {
        return raw("GET " + path + " HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n");
    }

    private static int status(String response) {
        return Integer.parseInt(response.substring(9, 12));
    }

    private static JsonNode body(String response) throws IOException {
        return TestServer.JSON.readTree(response.substring(response.indexOf("\r\n\r\n") + 4));
    }

    private static void assertSentence(String response) throws IOException {
        assertTrue(response.toLowerCase().contains("content-type: application/json"), response);
        assertFalse(response.contains("<html") || response.contains("Jetty") || response.contains("Javalin"),
                response);
        assertTrue(body(response).get("error").asText().matches("[a-z].{10,}"), response);
    }

    @Test
    void aFieldGivenTwiceIsRefused() throws Exception {
        TestServer.Reply r = server.post("/api/login", null, "{\"user\":\"nobody\",\"user\":\"manager\",\"secret\":\""
                + server.managerSecret + "\"}");
        assertEquals(400, r.status(), r.raw());
        assertEquals("the field 'user' is given twice at line 1, column 24: send each field once",
                r.body().get("error").asText());
    }

    @Test
    void whatJettyRefusesItselfIsAJsonSentenceToo() throws Exception {
        String longLine = get("/" + "a".repeat(20_000), "127.0.0.1");
        assertEquals(414, status(longLine), longLine);
        assertSentence(longLine);
        String bigHeader = raw("GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + "a".repeat(20_000)
                + "\r\n\r\n");
        assertEquals(431, status(bigHeader), bigHeader);
        assertSentence(bigHeader);
        String noHost = raw("GET /api/health HTTP/1.1\r\n\r\n");
        assertEquals(400, status(noHost), noHost);
        assertSentence(noHost);
        assertTrue(noHost.contains("X-Content-Type-Options: nosniff"), noHost);
        String badAddress = get("/%zz", "127.0.0.1");
        assertEquals(400, status(badAddress), badAddress);
        assertSentence(badAddress);
    }

    @Test
    void aWrongMethodIs405AndSaysWhichItTakes() throws Exception {
        TestServer.Reply r = server.delete("/api/plan", nurse);
        assertEquals(405, r.status(), r.raw());
        assertEquals("DELETE is not allowed on /api/plan; it takes GET", r.body().get("error").asText());
        assertEquals(404, server.get("/api/nothing-here", nurse).status());
        assertEquals("no such endpoint: GET /api/nothing-here (docs/openapi.yaml lists them)",
                server.get("/api/nothing-here", nurse).body().get("error").asText());
    }

    @Test
    void headOnTheApiIsNotAnsweredWithoutItsChecks() throws Exception {
        HttpResponse<String> audit = server.http().send(HttpRequest.newBuilder(server.uri("/api/audit"))
                .method("HEAD", HttpRequest.BodyPublishers.noBody()).build(), HttpResponse.BodyHandlers.ofString());
        assertEquals(405, audit.statusCode(), "HEAD /api/audit without a token");
        assertEquals("GET", audit.headers().firstValue("Allow").orElse(""));
        HttpResponse<String> health = server.http().send(HttpRequest.newBuilder(server.uri("/api/health"))
                .method("HEAD", HttpRequest.BodyPublishers.noBody()).build(), HttpResponse.BodyHandlers.ofString());
        assertEquals(200, health.statusCode());
    }

    @Test
    void everyAnswerCarriesTheSecurityHeaders() throws Exception {
        for (String path : List.of("/api/health", "/api/plan", "/")) {
            HttpResponse<String> r = server.http().send(HttpRequest.newBuilder(server.uri(path)).build(),
                    HttpResponse.BodyHandlers.ofString());
            var h = r.headers();
            assertEquals("nosniff", h.firstValue("X-Content-Type-Options").orElse(""), path);
            assertTrue(h.firstValue("Content-Security-Policy").orElse("").contains("frame-ancestors 'none'"), path);
            assertEquals("no-referrer", h.firstValue("Referrer-Policy").orElse(""), path);
            if (path.startsWith("/api/")) {
                assertEquals("no-store", h.firstValue("Cache-Control").orElse(""), path + " " + r.statusCode());
            }
        }
        HttpResponse<String> login = server.http().send(HttpRequest.newBuilder(server.uri("/api/login"))
                .header("Content-Type", "application/json").POST(HttpRequest.BodyPublishers.ofString("{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}")).build(),
                HttpResponse.BodyHandlers.ofString());
        assertEquals(200, login.statusCode());
        assertEquals("no-store", login.headers().firstValue("Cache-Control").orElse(""), "the token is not cached");
    }

    @Test
    void aNameThisServerDoesNotHaveIsRefused() throws Exception {
        String rebound = get("/api/health", "attacker.example:" + server.port);
        assertEquals(421, status(rebound), rebound);
        assertTrue(body(rebound).get("error").asText().startsWith("this server does not answer to the name"
                + " 'attacker.example'"), rebound);
        for (String host : List.of("127.0.0.1:" + server.port, "localhost:" + server.port, "[::1]:" + server.port)) {
            assertEquals(200, status(get("/api/health", host)), host);
        }
    }

    @Test
    void wordsThePolicyBaseCannotReadAreRefusedAtTheDoor() throws Exception {
        String emoji = "{\"service\":\"deliverObject\",\"for\":\"\uD83D\uDE00\",\"from\":\"nursesRoom\","
                + "\"to\":\"maleWard\"}";
        TestServer.Reply r = server.post("/api/requests", nurse, emoji);
        assertEquals(400, r.status(), r.raw());
        assertEquals("the field 'for' holds U+1F600, a character beyond U+FFFF that the Policy-Base cannot read;"
                + " use letters, digits and punctuation", r.body().get("error").asText());
        String nul = "{\"service\":\"deliverMedicine\",\"for\":\"p02\",\"from\":\"nursesRoom\",\"to\":\"ma\\u0000le\"}";
        r = server.post("/api/requests", nurse, nul);
        assertEquals(400, r.status(), r.raw());
        assertTrue(r.body().get("error").asText().startsWith("the field 'to' holds the control character U+0000"));
        String escape = "{\"service\":\"deliverObject\",\"for\":\"p02\",\"from\":\"nursesRoom\",\"to\":\"maleWard\","
                + "\"item\":{\"category\":\"\\u001b[31mMail\"}}";
        r = server.post("/api/requests", nurse, escape);
        assertEquals(400, r.status(), r.raw());
        assertTrue(r.body().get("error").asText().startsWith("the field 'item category' holds the control"
                + " character U+001B"), r.raw());
        String longOne = "{\"service\":\"deliverObject\",\"for\":\"p02\",\"from\":\"nursesRoom\",\"to\":\"maleWard\","
                + "\"item\":{\"category\":\"" + "M".repeat(5000) + "\"}}";
        r = server.post("/api/requests", nurse, longOne);
        assertEquals(400, r.status(), r.raw());
        assertEquals("the field 'item category' is 5000 characters long; it takes at most 64",
                r.body().get("error").asText());
        assertEquals(0, server.get("/api/plan", nurse).body().get("order").size(), "nothing was planned");
    }

    @Test
    void thePublicBrakeEventNamesNobody() throws Exception {
        try (EventStreamClient panel = new EventStreamClient(server, patient).awaitConnected()) {
            assertEquals(200, server.post("/api/robot/brake", nurse, null).status());
            JsonNode braked = panel.await(e -> e.path("kind").asText().equals("braked"), 10_000);
            assertFalse(braked.toString().contains("n01"), braked.toString());
            assertEquals(200, server.post("/api/robot/release", nurse, null).status());
        }
        JsonNode audit = server.get("/api/audit?last=5", server.manager()).body();
        assertTrue(audit.toString().contains("\"user\":\"n01\",\"action\":\"brake\""), "the audit log says who");
    }

    @Test
    void aBodyCutOffByItsClientLogsNoError() throws Exception {
        PrintStream was = System.err;
        ByteArrayOutputStream log = new ByteArrayOutputStream();
        System.setErr(new PrintStream(log, true, StandardCharsets.UTF_8));
        String answer;
        try {
            answer = raw("POST /api/login HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                    + "Content-Length: 1000\r\n\r\n{\"us");
        } finally {
            System.setErr(was);
        }
        String logged = log.toString(StandardCharsets.UTF_8);
        assertFalse(logged.contains("ERROR"), logged);
        assertTrue(answer.isEmpty() || status(answer) == 400, answer);
    }

    @Test
    void aBurstOfClientsDoesNotGrowTheThreadsBeyondThePool() throws Exception {
        List<CompletableFuture<HttpResponse<String>>> burst = new ArrayList<>();
        for (int i = 0; i < 200; i++) {
            burst.add(java.net.http.HttpClient.newHttpClient().sendAsync(HttpRequest.newBuilder(
                    server.uri("/api/login")).POST(HttpRequest.BodyPublishers.ofString(
                    "{\"user\":\"ghost" + i + "\",\"secret\":\"wrong-secret\"}")).build(),
                    HttpResponse.BodyHandlers.ofString()));
        }
        long most = 0;
        for (CompletableFuture<HttpResponse<String>> f : burst) {
            most = Math.max(most, Thread.getAllStackTraces().keySet().stream()
                    .filter(t -> t.getName().startsWith(HttpHardening.THREAD_NAME)).count());
            f.join();
        }
        assertTrue(most > 0 && most <= HttpHardening.MAX_THREADS, most + " server threads");
    }
}
