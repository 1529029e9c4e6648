package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The server under attack (issue 27): real clients on loopback that send their bodies a byte at a time or never
 * read their event stream, against a real server. The brake and the other clients must not notice them.
 */
class SlowClientsTest {
    /** Slow-body connections held open at once: more than Jetty has threads (250 by default). */
    static final int SLOW = 500;

    private static TestServer server;
    private static String nurse;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-slow-test"), "--speed", "20");
        nurse = server.addAndLogin(server.manager(), "n01", "nurse-secret-1");
    }

    @AfterAll
    static void stop() throws Exception {
        server.close();
    }

    /** A connection that announces a 10 KB log-in body and sends one byte of it. */
    private static Socket slowBody() throws IOException {
        Socket s = new Socket("127.0.0.1", server.port);
        OutputStream out = s.getOutputStream();
        out.write(("POST /api/login HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                + "Content-Length: 10240\r\n\r\n{").getBytes(StandardCharsets.US_ASCII));
        out.flush();
        return s;
    }

    /** @return the status line's code the server has sent on the socket, or 0 when it sends none within ms */
    private static int statusOf(Socket s, int ms) throws IOException {
        s.setSoTimeout(ms);
        InputStream in = s.getInputStream();
        byte[] head = new byte[12];
        int n = 0;
        try {
            while (n < head.length) {
                int r = in.read(head, n, head.length - n);
                if (r < 0) {
                    break;
                }
                n += r;
            }
        } catch (SocketTimeoutException e) {
            return 0;
        }
        String line = new String(head, 0, n, StandardCharsets.US_ASCII);
        return line.startsWith("HTTP/1.1 ") ? Integer.parseInt(line.substring(9, 12)) : -1;
    }

    @Test
    void theBrakeAndHealthAnswerWhileHundredsOfBodiesTrickleIn() throws Exception {
        List<Socket> slow = new ArrayList<>();
        try {
            for (int i = 0; i < SLOW; i++) {
                slow.add(slowBody());
            }
            long t0 = System.nanoTime();
            TestServer.Reply health = server.get("/api/health", null);
            long healthMs = (System.nanoTime() - t0) / 1_000_000;
            t0 = System.nanoTime();
            TestServer.Reply brake = server.post("/api/robot/brake", nurse, null);
            long brakeMs = (System.nanoTime() - t0) / 1_000_000;
            System.out.println("SlowClientsTest: with " + SLOW + " slow bodies open, health answered in " + healthMs
                    + " ms, the brake in " + brakeMs + " ms");
            assertEquals(200, health.status(), health.raw());
            assertEquals(200, brake.status(), brake.raw());
            assertEquals("brake", brake.body().get("command").asText(), brake.raw());
            // Generous: the point is that it answers, not how fast a shared 2-core machine is.
            assertTrue(brakeMs < 5_000, "the brake took " + brakeMs + " ms");
            assertTrue(healthMs < 5_000, "health took " + healthMs + " ms"); // before issue 27: 28 s
            assertEquals(200, server.post("/api/robot/release", nurse, null).status());

            // Past its share a client's bodies are refused at once (which ones depends on Jetty's order); the
            // others time out whole. Each socket is read until its answer comes, so no timing is assumed.
            int timeout = (int) FrontDoor.BODY_TIME.toMillis() * 3;
            java.util.Map<Integer, Integer> answers = new java.util.TreeMap<>();
            for (Socket s : slow) {
                answers.merge(statusOf(s, timeout), 1, Integer::sum);
            }
            assertEquals(java.util.Map.of(429, SLOW - FrontDoor.UNFINISHED_PER_CLIENT, 408,
                    FrontDoor.UNFINISHED_PER_CLIENT), answers, "status: how many sockets got it");
            assertEquals(200, server.get("/api/health", null).status());
        } finally {
            for (Socket s : slow) {
                s.close();
            }
        }
    }

    /** Rounds of brake and release (two public events each) while one panel does not read its stream. */
    static final int ROUNDS = 1000;

    @Test
    void threePanelsThatDoNotReadLoseOnlyTheirOwnEventsAndAreToldSo() throws Exception {
        String manager = server.manager();
        List<Socket> stalled = new ArrayList<>();
        try (EventStreamClient reading = new EventStreamClient(server, nurse)) {
            for (String p : List.of("p02", "p03", "p04")) {
                String patient = server.addAndLogin(manager, p, "patient-secret-" + p);
                Socket s = new Socket();
                stalled.add(s);
                s.setReceiveBufferSize(1024); // a small window, so that the server's side fills soon
                s.connect(new java.net.InetSocketAddress("127.0.0.1", server.port));
                s.getOutputStream().write(("GET /api/events?token=" + patient + " HTTP/1.1\r\nHost: 127.0.0.1"
                        + "\r\nAccept: text/event-stream\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
            }
            reading.awaitConnected();
            long worst = 0;
            for (int i = 0; i < ROUNDS; i++) {
                assertEquals(200, server.post("/api/robot/brake", nurse, null).status());
                long t0 = System.nanoTime();
                assertEquals(200, server.post("/api/robot/release", nurse, null).status());
                reading.await(e -> e.get("kind").asText().equals("released"), 10_000);
                worst = Math.max(worst, (System.nanoTime() - t0) / 1_000_000);
            }
            System.out.println("SlowClientsTest: " + ROUNDS + " brake/release rounds with " + stalled.size()
                    + " panels not reading, the reading panel got each release within " + worst + " ms at worst");
            // Now each stalled panel reads, until it is told it lost events or its stream has nothing more.
            for (Socket s : stalled) {
                String told = readUntilLost(s);
                System.out.println("SlowClientsTest: a stalled panel was told: " + told);
                assertTrue(told != null, "a stalled panel was not told it lost events");
            }
        } finally {
            for (Socket s : stalled) {
                s.close();
            }
        }
    }

    /** @return the "event: lost" the socket's stream holds (read until it), or null when it holds none */
    private static String readUntilLost(Socket stalled) throws IOException {
        stalled.setSoTimeout(5_000);
        InputStream in = stalled.getInputStream();
        StringBuilder got = new StringBuilder();
        byte[] buf = new byte[8192];
        try {
            int n;
            while (got.indexOf("event: lost") < 0 && (n = in.read(buf)) > 0) {
                got.append(new String(buf, 0, n, StandardCharsets.UTF_8));
                if (got.length() > 64_000 && got.indexOf("event: lost") < 0) {
                    got.delete(0, got.length() - 1_000);
                }
            }
        } catch (SocketTimeoutException quiet) {
            // all it had was read
        }
        int at = got.indexOf("event: lost");
        return at < 0 ? null : got.substring(at, Math.min(got.length(), at + 200)).replace("\n", " | ");
    }
}
