package kbh.server;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.io.Content;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.handler.QoSHandler;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.thread.Scheduler;

/**
 * The Jetty handler ahead of the API (issue 27, rows 2 and the brake's own path). Three things happen here before
 * any API handler holds a thread:
 *
 * <ul>
 *   <li>the brake is taken off to the {@link BrakeLane};
 *   <li>a request body is read without holding a thread (Jetty's asynchronous content), at most
 *       {@link #BODY_TIME} for the whole of it and at most {@link #UNFINISHED_PER_CLIENT} unfinished bodies per
 *       client address: a client that sends its body a byte a second ties up neither threads nor, past its
 *       share, memory;
 *   <li>the API's handlers then run at most {@link #BUSY} at once (Jetty's QoSHandler suspends the rest without a
 *       thread), so that Jetty always has threads left to read requests and to pass the brake on.
 * </ul>
 *
 * The event stream goes past the limit: a panel's stream stays open for hours and would hold its place for ever.
 */
final class FrontDoor extends Handler.Wrapper {
    /** How long a whole request body may take to arrive: a form of a few hundred bytes needs milliseconds. */
    static final Duration BODY_TIME = Duration.ofSeconds(10);
    /** Unfinished request bodies one client address may have at once; a panel sends one at a time. */
    static final int UNFINISHED_PER_CLIENT = 16;
    /** API handlers running at once; the others wait their turn without a thread. */
    static final int BUSY = 64;

    private final BrakeLane brake;
    private final QoSHandler busy = new QoSHandler();
    private final ConcurrentHashMap<String, AtomicInteger> unfinished = new ConcurrentHashMap<>();

    FrontDoor(BrakeLane brake) {
        this.brake = brake;
        busy.setMaxRequestCount(BUSY);
        busy.setMaxSuspend(RobotControlUnit.ANSWER_TIME);
        busy.setRejectStatusCode(503);
        setHandler(busy); // Javalin puts its servlet context inside the innermost wrapper: inside the limit
    }

    @Override
    public boolean handle(Request request, Response response, Callback callback) throws Exception {
        if (BrakeLane.isBrake(request)) {
            brake.serve(request, response, callback);
            return true;
        }
        if (Request.getPathInContext(request).equals("/api/events")) {
            Handler api = busy.getHandler();
            return api != null && api.handle(request, response, callback);
        }
        long length = request.getHeaders().getLongField(HttpHeader.CONTENT_LENGTH);
        boolean chunked = request.getHeaders().contains(HttpHeader.TRANSFER_ENCODING);
        if (length <= 0 && !chunked) {
            return busy.handle(request, response, callback);
        }
        if (length > DISCARD_MAX) {
            refuse(response, callback, 413, TOO_LARGE);
            return true;
        }
        readThenHandle(request, response, callback, length > KbhServer.MAX_BODY);
        return true;
    }

    /** A body over the limit but not absurd is read and dropped before the 413, so that its client reads the 413. */
    static final long DISCARD_MAX = 1024 * 1024;
    private static final String TOO_LARGE = "the body is larger than " + KbhServer.MAX_BODY + " bytes";

    /** Reads the whole body without a thread, within the time and the client's share, then hands it on. */
    private void readThenHandle(Request request, Response response, Callback callback, boolean tooLarge) {
        String client = String.valueOf(Request.getRemoteAddr(request));
        AtomicInteger mine = unfinished.computeIfAbsent(client, k -> new AtomicInteger());
        if (mine.incrementAndGet() > UNFINISHED_PER_CLIENT) {
            mine.decrementAndGet();
            refuse(response, callback, 429, "this address has " + UNFINISHED_PER_CLIENT + " request bodies still"
                    + " arriving; finish one before you send another");
            return;
        }
        AtomicBoolean over = new AtomicBoolean();
        Scheduler.Task timer = request.getComponents().getScheduler().schedule(() -> {
            if (over.compareAndSet(false, true)) {
                mine.decrementAndGet();
                refuse(response, callback, 408, "the request body did not arrive within " + BODY_TIME.toSeconds()
                        + " s; send it again whole");
            }
        }, BODY_TIME.toMillis(), TimeUnit.MILLISECONDS);
        java.util.concurrent.CompletableFuture<byte[]> read = tooLarge ? dropAll(request)
                : Content.Source.asByteArrayAsync(request, KbhServer.MAX_BODY);
        read.whenComplete((body, failure) -> {
            if (!over.compareAndSet(false, true)) {
                return; // too late: the client was told already
            }
            timer.cancel();
            mine.decrementAndGet();
            if (tooLarge || failure != null && !(unwrap(failure) instanceof java.io.IOException)) {
                refuse(response, callback, 413, TOO_LARGE); // a chunked body past the limit fails the read
                return;
            }
            if (failure != null) {
                refuse(response, callback, 400, "the request body could not be read whole; send it again");
                return;
            }
            try {
                if (!busy.handle(new Buffered(request, body), response, callback)) {
                    refuse(response, callback, 404, "no such endpoint: " + request.getMethod() + " "
                            + Request.getPathInContext(request) + " (docs/openapi.yaml lists them)");
                }
            } catch (Exception e) {
                callback.failed(e);
            }
        });
    }

    private static java.util.concurrent.CompletableFuture<byte[]> dropAll(Request request) {
        java.util.concurrent.CompletableFuture<byte[]> done = new java.util.concurrent.CompletableFuture<>();
        Content.Source.consumeAll(request, Callback.from(() -> done.complete(null), done::completeExceptionally));
        return done;
    }

    private static Throwable unwrap(Throwable t) {
        return t instanceof java.util.concurrent.CompletionException && t.getCause() != null ? t.getCause() : t;
    }

    /** One JSON sentence; the connection closes after it, since the rest of its body will not be read. */
    private static void refuse(Response response, Callback callback, int status, String message) {
        response.getHeaders().put(HttpHeader.CONNECTION, "close");
        BrakeLane.write(response, callback, new BrakeLane.Answer(status, new Views.ErrorView(message, null)));
    }

    /** A request whose body has arrived whole: the API reads it from memory. */
    private static final class Buffered extends Request.Wrapper {
        private Content.Chunk left;

        Buffered(Request request, byte[] body) {
            super(request);
            left = Content.Chunk.from(ByteBuffer.wrap(body), true);
        }

        @Override
        public synchronized Content.Chunk read() {
            Content.Chunk c = left;
            left = Content.Chunk.EOF;
            return c;
        }

        @Override
        public void demand(Runnable demandCallback) {
            demandCallback.run();
        }

        @Override
        public boolean consumeAvailable() {
            return true;
        }
    }
}
