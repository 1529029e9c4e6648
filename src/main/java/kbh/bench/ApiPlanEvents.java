package kbh.bench;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.UncheckedIOException;
import java.net.http.HttpResponse;
import java.util.Iterator;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.stream.Stream;

/**
 * The server-sent event stream of {@code kbh serve}, read on a thread of its own, which notes when each "plan"
 * event naming a request arrives. The time is taken as the line is read, so a waiter that comes later still gets
 * the arrival time, not its own.
 */
final class ApiPlanEvents implements AutoCloseable {
    private final HttpResponse<Stream<String>> stream;
    private final ObjectMapper json;
    /** Arrival (System.nanoTime) of the plan event of each request id; made by whichever side comes first. */
    private final Map<Long, CompletableFuture<Long>> arrivals = new ConcurrentHashMap<>();
    private final CountDownLatch connected = new CountDownLatch(1);
    private final Thread reader;

    /** Starts reading the stream, whose headers have come with status 200. */
    ApiPlanEvents(HttpResponse<Stream<String>> stream, ObjectMapper json) {
        this.stream = stream;
        this.json = json;
        this.reader = new Thread(this::read, "bench-events");
        reader.setDaemon(true);
        reader.start();
    }

    /**
     * Waits until the stream has sent its first line (a comment or an event): the server sends its "connected"
     * comment once the panel has joined, so the plan events of requests posted from then on reach it.
     */
    void awaitConnected(ServeProcess s) throws InterruptedException {
        if (!connected.await(ApiCalls.EVENTS_CONNECT_SECONDS, TimeUnit.SECONDS)) {
            throw s.failure("the event stream sent nothing within " + ApiCalls.EVENTS_CONNECT_SECONDS
                    + " s of connecting (Content-Type " + stream.headers().firstValue("Content-Type").orElse("none")
                    + ")");
        }
    }

    /**
     * @return when the plan event of the request arrived (System.nanoTime)
     * @throws TimeoutException when it has not within the bound
     * @throws ExecutionException when the stream could not be read
     */
    long awaitPlan(long request, long seconds) throws InterruptedException, ExecutionException, TimeoutException {
        return arrival(request).get(seconds, TimeUnit.SECONDS);
    }

    /** @return false once the stream has ended */
    boolean reading() {
        return reader.isAlive();
    }

    private CompletableFuture<Long> arrival(long request) {
        return arrivals.computeIfAbsent(request, k -> new CompletableFuture<>());
    }

    private void read() {
        try {
            Iterator<String> it = stream.body().iterator();
            while (it.hasNext()) {
                String line = it.next();
                long now = System.nanoTime();
                if (line.startsWith(":")) {
                    connected.countDown();
                } else if (line.startsWith("data:")) {
                    connected.countDown();
                    JsonNode e = json.readTree(line.substring(5).trim());
                    if ("plan".equals(e.path("kind").asText()) && e.has("request")) {
                        arrival(e.get("request").asLong()).complete(now);
                    }
                }
            }
        } catch (JsonProcessingException e) {
            arrivals.values().forEach(f -> f.completeExceptionally(e));
        } catch (UncheckedIOException | IllegalStateException e) {
            // the stream was closed: the run is over, or the server went away (the waits time out)
        }
    }

    /** Ends the stream, and with it the reader. */
    @Override
    public void close() {
        stream.body().close();
    }
}
