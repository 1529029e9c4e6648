package kbh.server;

import com.fasterxml.jackson.databind.JsonNode;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.stream.Stream;

/** A panel on the event stream: reads Server-Sent Events through the JDK's HTTP client, one JSON event a line. */
final class EventStreamClient implements AutoCloseable {
    private final BlockingQueue<JsonNode> events = new LinkedBlockingQueue<>();
    private final List<JsonNode> seen = new ArrayList<>();
    private final CompletableFuture<HttpResponse<Stream<String>>> response;
    final CompletableFuture<Void> connected = new CompletableFuture<>();
    /** Completes when the server ends the stream (or the test closes it). */
    final CompletableFuture<Void> ended = new CompletableFuture<>();

    EventStreamClient(TestServer server, String token) {
        this(server, token, false);
    }

    /** @param poses true to take the robot's pose events too (ten a second), as the web panel's map does */
    EventStreamClient(TestServer server, String token, boolean poses) {
        HttpRequest r = HttpRequest.newBuilder(server.uri("/api/events?token=" + token + (poses ? "&pose=1" : "")))
                .header("Accept", "text/event-stream").build();
        response = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build()
                .sendAsync(r, HttpResponse.BodyHandlers.ofLines());
        response.thenAccept(resp -> {
            Thread t = new Thread(() -> {
                try {
                    resp.body().forEach(this::line);
                } catch (java.io.UncheckedIOException closed) {
                    // the test closed the stream
                } finally {
                    ended.complete(null);
                }
            }, "sse-test-reader");
            t.setDaemon(true);
            t.start();
        });
    }

    /** The frame being read ("event", "changed", "lost", "pose"): only timeline events are collected. */
    private String frame = "event";
    /** How many "changed" frames came: events this session may not see, without their content. */
    final java.util.concurrent.atomic.AtomicInteger changed = new java.util.concurrent.atomic.AtomicInteger();

    private void line(String l) {
        if (l.startsWith("event:")) {
            frame = l.substring(6).trim();
            if (frame.equals("changed")) {
                changed.incrementAndGet();
            }
        } else if (l.isEmpty()) {
            frame = "event";
        } else if (l.startsWith(": connected")) {
            connected.complete(null);
        } else if (l.startsWith("data:") && !frame.equals("changed")) {
            try {
                events.add(TestServer.JSON.readTree(l.substring(5).trim()));
            } catch (java.io.IOException e) {
                throw new IllegalStateException("not JSON on the event stream: " + l, e);
            }
        }
    }

    /** Waits until the server says the stream is connected. */
    EventStreamClient awaitConnected() throws Exception {
        connected.get(10, TimeUnit.SECONDS);
        return this;
    }

    /** @return the first event (from now, after those already taken) that matches, or fails after the timeout */
    JsonNode await(Predicate<JsonNode> match, long timeoutMs) throws InterruptedException {
        long deadline = System.currentTimeMillis() + timeoutMs;
        while (System.currentTimeMillis() < deadline) {
            JsonNode e = events.poll(deadline - System.currentTimeMillis(), TimeUnit.MILLISECONDS);
            if (e == null) {
                break;
            }
            seen.add(e);
            if (match.test(e)) {
                return e;
            }
        }
        throw new AssertionError("no matching event within " + timeoutMs + " ms; saw " + seen);
    }

    /** @return every event taken so far by {@link #await} */
    List<JsonNode> seen() {
        return seen;
    }

    /** Takes what else has arrived, waiting up to ms for more. */
    List<JsonNode> drain(long ms) throws InterruptedException {
        Thread.sleep(ms);
        events.drainTo(seen);
        return seen;
    }

    @Override
    public void close() {
        response.thenAccept(resp -> resp.body().close());
        response.cancel(true);
    }
}
