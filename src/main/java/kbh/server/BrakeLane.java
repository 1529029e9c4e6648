package kbh.server;

import java.nio.ByteBuffer;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.RejectedExecutionException;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.util.Callback;

/**
 * The emergency brake's own path into the robot control unit: {@code POST /api/robot/brake} (every robot) and a
 * fleet's {@code POST /api/robots/NAME/brake} (one robot) are taken by the {@link FrontDoor} before any other
 * request's body is read or any API handler runs, and carried out on two threads of their own, so that no slow,
 * busy or flooding client can make a brake wait for a thread. The answer is written without blocking: a client
 * that does not read its answer holds none of these threads either.
 */
final class BrakeLane implements AutoCloseable {
    /** The path of the brake of every robot. */
    static final String PATH = "/api/robot/brake";
    /** The path of one robot's brake: {@code /api/robots/NAME/brake}. */
    private static final java.util.regex.Pattern ONE = java.util.regex.Pattern.compile("/api/robots/([^/]+)/brake");

    /** The brake's answer: its status and JSON. */
    record Answer(int status, Object json) {
    }

    /** Brakes for a bearer token (null when none was sent) and a robot's name (null: every robot). */
    private final java.util.function.BiFunction<String, String, Object> brake;
    private final ExecutorService threads = Executors.newFixedThreadPool(2, r -> {
        Thread t = new Thread(r, "brake-lane");
        t.setDaemon(true);
        t.setPriority(Thread.MAX_PRIORITY);
        return t;
    });

    /**
     * @param brake brakes for a bearer token (null when none was sent) and a robot's name (null: every robot), and
     *     returns the command's reply
     */
    BrakeLane(java.util.function.BiFunction<String, String, Object> brake) {
        this.brake = brake;
    }

    /** @return true when the request is a brake's (POST on its path): then it is served here */
    static boolean isBrake(Request request) {
        String path = Request.getPathInContext(request);
        return "POST".equals(request.getMethod()) && (PATH.equals(path) || ONE.matcher(path).matches());
    }

    /** Serves the brake on the lane's threads; the caller's thread returns at once. */
    void serve(Request request, Response response, Callback callback) {
        String token = bearer(request.getHeaders().get(HttpHeader.AUTHORIZATION));
        if (request.getLength() != 0) {
            // The lane reads no body: the connection cannot be used again, and the client is told so, or its next
            // request on it would meet a closed socket.
            response.getHeaders().put(HttpHeader.CONNECTION, "close");
        }
        java.util.regex.Matcher one = ONE.matcher(Request.getPathInContext(request));
        String robot = one.matches() ? decoded(one.group(1)) : null;
        try {
            threads.execute(() -> write(response, callback, answer(token, robot)));
        } catch (RejectedExecutionException e) { // the server is closing
            write(response, callback, new Answer(503, new Views.ErrorView("the server is stopping; the robot stops"
                    + " with it", null)));
        }
    }

    private Answer answer(String token, String robot) {
        try {
            return new Answer(200, brake.apply(token, robot));
        } catch (ApiException e) {
            return new Answer(e.status(), new Views.ErrorView(e.getMessage(), e.rule()));
        } catch (RuntimeException e) {
            return new Answer(500, new Views.ErrorView("the brake could not be passed to the robot ("
                    + e.getClass().getSimpleName() + "); the server's log has the details", null));
        }
    }

    static void write(Response response, Callback callback, Answer a) {
        byte[] body;
        try {
            body = ApiJson.MAPPER.writeValueAsBytes(a.json());
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            callback.failed(e);
            return;
        }
        response.setStatus(a.status());
        response.getHeaders().put(HttpHeader.CONTENT_TYPE, "application/json");
        response.write(true, ByteBuffer.wrap(body), callback);
    }

    /** @return a path segment as the API's router reads it (%20 a space); one that does not decode, as it came */
    private static String decoded(String segment) {
        try {
            return java.net.URLDecoder.decode(segment.replace("+", "%2B"), java.nio.charset.StandardCharsets.UTF_8);
        } catch (IllegalArgumentException e) {
            return segment; // no robot has such a name: the 404 names it as sent
        }
    }

    private static String bearer(String h) {
        return h != null && h.regionMatches(true, 0, "Bearer ", 0, 7) ? h.substring(7).trim() : null;
    }

    @Override
    public void close() {
        threads.shutdown();
    }
}
