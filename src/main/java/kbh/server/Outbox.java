package kbh.server;

import io.javalin.http.sse.SseClient;
import java.util.Map;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * What is still to be written to one panel's event stream: a bounded queue and a thread of its own that writes
 * it. Writing to a socket blocks while the panel does not read (up to Jetty's idle timeout); it blocks only this
 * thread. When the queue is full, new events are dropped and counted, and the panel is told how many it lost
 * before the next one it gets, so that it reloads what it shows (issue 27, row 3).
 */
final class Outbox {
    /** Events a panel may be behind by before it loses the newest: minutes of a busy ward's timeline. */
    static final int CAPACITY = 256;

    /**
     * The kernel's send buffer of an event stream's socket. Left to itself Linux grows it to megabytes, which hides
     * a panel that does not read for minutes and holds that memory for it; a small one makes it show up here, in
     * this bounded queue, within a few hundred events.
     */
    static final int SOCKET_BUFFER = 32 * 1024;

    /** One SSE frame: its event name, JSON data and id (null for none). */
    record Frame(String event, String data, String id) {
    }

    private static final Frame STOP = new Frame(null, null, null);

    private final SseClient sse;
    private final String user;
    private final BlockingQueue<Frame> queue = new ArrayBlockingQueue<>(CAPACITY);
    private final AtomicLong lost = new AtomicLong();
    private volatile Thread writer;
    private volatile boolean closed;

    Outbox(SseClient sse, String user) {
        this.sse = sse;
        this.user = user;
        limitSocketBuffer(sse);
    }

    private static void limitSocketBuffer(SseClient sse) {
        try {
            Object transport = org.eclipse.jetty.ee10.servlet.ServletContextRequest.getServletContextRequest(
                    sse.ctx().req()).getConnectionMetaData().getConnection().getEndPoint().getTransport();
            if (transport instanceof java.nio.channels.SocketChannel channel) {
                channel.setOption(java.net.StandardSocketOptions.SO_SNDBUF, SOCKET_BUFFER);
            }
        } catch (java.io.IOException | RuntimeException e) {
            // Not a plain socket (a test's, a proxy's): the queue still bounds what this server holds for it.
        }
    }

    /** Starts the writer: first, on it, the panel's past events and greeting, then the queue. */
    void start(Runnable first) {
        Thread t = new Thread(() -> run(first), "event-stream-" + user);
        t.setDaemon(true);
        writer = t;
        t.start();
    }

    /** Queues a timeline event; when the panel is too far behind, it is lost and counted. Never blocks. */
    void offer(Frame f) {
        if (!closed && !queue.offer(f)) {
            lost.incrementAndGet();
        }
    }

    /** Queues a pose, only when the queue has room to spare: poses never crowd out timeline events. */
    void offerPose(Frame f) {
        if (!closed && queue.remainingCapacity() > CAPACITY / 2) {
            queue.offer(f);
        }
    }

    /** Writes a frame now (the writer thread only). */
    void write(Frame f) {
        if (f.id() == null) {
            sse.sendEvent(f.event(), f.data());
        } else {
            sse.sendEvent(f.event(), f.data(), f.id());
        }
    }

    /** Stops the writer; what is queued is dropped (the panel has gone, or the server stops). */
    void close() {
        closed = true;
        queue.clear();
        queue.offer(STOP);
    }

    private void run(Runnable first) {
        try {
            first.run();
            while (!closed) {
                Frame f = queue.poll(1, TimeUnit.SECONDS); // a second at most: a loss is told even when all is quiet
                if (f == STOP) {
                    return;
                }
                long missed = lost.getAndSet(0);
                if (missed > 0) {
                    write(new Frame("lost", ApiJson.MAPPER.writeValueAsString(Map.of("lost", missed, "message",
                            missed + " event(s) were not sent to you because your connection did not keep up; reload"
                                    + " the requests (GET /api/requests) to see where things stand")), null));
                }
                if (f != null) {
                    write(f);
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (com.fasterxml.jackson.core.JsonProcessingException | RuntimeException e) {
            // The panel has gone away (a write failed after Jetty's idle timeout): its stream closes with it.
            closed = true;
            sse.close();
        }
    }
}
