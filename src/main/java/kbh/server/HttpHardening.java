package kbh.server;

import io.javalin.config.JavalinConfig;
import io.javalin.http.Context;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.BiConsumer;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.handler.ErrorHandler;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.thread.QueuedThreadPool;

/**
 * What every answer of {@code kbh serve} holds to, whatever the endpoint (docs/server.md, "What the HTTP layer
 * holds to"): the security headers, the Host check against DNS rebinding, JSON sentences even for the requests
 * Jetty refuses before Javalin sees them (414, 431, a bad request line), 405 for a wrong method, HEAD only where it
 * needs no token, and a bounded thread pool.
 */
final class HttpHardening {
    /** The most threads Jetty may run: enough for 8 busy panels and bcrypt log-ins on a small machine. */
    static final int MAX_THREADS = 32;
    /** The name of Jetty's threads (a test counts them). */
    static final String THREAD_NAME = "kbh-http";

    /** The names this server answers to besides IP literals and localhost (--bind's name, --allow-host). */
    private final Set<String> names = ConcurrentHashMap.newKeySet();

    /** Adds a name a client may put in its Host header (a DNS name of this machine). */
    void allow(String name) {
        names.add(normal(name));
    }

    void install(JavalinConfig config) {
        config.http.prefer405over404 = true;
        QueuedThreadPool pool = new QueuedThreadPool(MAX_THREADS, 4, 60_000);
        pool.setName(THREAD_NAME);
        config.jetty.threadPool = pool;
        config.jetty.modifyServer(server -> server.setErrorHandler(new JsonErrors()));
        config.routes.before(ctx -> {
            headers(ctx.res()::setHeader, ctx.path().startsWith("/api/"));
            checkHost(ctx);
            if (ctx.method() == io.javalin.http.HandlerType.HEAD && ctx.path().startsWith("/api/")
                    && !ctx.path().equals("/api/health")) {
                // Javalin answers HEAD of a GET route 200 without running it, token or not: the API offers no HEAD.
                ctx.header("Allow", "GET");
                throw new ApiException(405, "HEAD is not offered on " + ctx.path() + ": GET it, with a token");
            }
        });
    }

    /**
     * The headers of every answer: no sniffing a JSON text as HTML, no page framing the panel (clickjacking), the
     * panel's own scripts only, no address leaking in a Referer, and no cache keeping a token or a patient's
     * request.
     */
    static void headers(BiConsumer<String, String> put, boolean api) {
        put.accept("X-Content-Type-Options", "nosniff");
        put.accept("Content-Security-Policy", "default-src 'self'; frame-ancestors 'none'; base-uri 'none';"
                + " form-action 'none'; object-src 'none'");
        put.accept("X-Frame-Options", "DENY");
        put.accept("Referrer-Policy", "no-referrer");
        if (api) {
            put.accept("Cache-Control", "no-store");
        }
    }

    /**
     * A web page on another site can make a browser send its requests to 127.0.0.1 by renaming its own address to
     * it (DNS rebinding); its Host header still names that site. An IP literal cannot be renamed, so only names
     * are checked.
     */
    private void checkHost(Context ctx) {
        String host = ctx.header("Host");
        if (host == null) {
            return; // HTTP/1.0 without a Host: no browser sends that
        }
        String name = normal(host.startsWith("[") ? host.substring(0, host.indexOf(']') + 1)
                : host.replaceFirst(":\\d*$", ""));
        if (name.startsWith("[") || name.matches("\\d{1,3}(\\.\\d{1,3}){3}") || name.equals("localhost")
                || names.contains(name)) {
            return;
        }
        throw new ApiException(421, "this server does not answer to the name '" + kbh.util.Printable.inLine(name)
                + "' (a page of another site could use it to reach this robot): use its address, or start it with"
                + " kbh serve --allow-host " + kbh.util.Printable.inLine(name));
    }

    private static String normal(String name) {
        String n = name.trim().toLowerCase(Locale.ROOT);
        return n.endsWith(".") ? n.substring(0, n.length() - 1) : n;
    }

    /** What Jetty answers itself (a request it cannot parse, too long an address or headers): a JSON sentence. */
    static String sentence(int status) {
        return switch (status) {
            case 414 -> "the address is too long: the server takes up to 8 KB of request line";
            case 431 -> "the request's headers are too large: the server takes up to 8 KB of them";
            case 413 -> "the body is larger than " + KbhServer.MAX_BODY + " bytes";
            case 400 -> "the request is not valid HTTP/1.1 (a bad request line, address, header or a missing Host):"
                    + " nothing was done";
            case 408 -> "the request did not arrive in time: nothing was done";
            default -> "the server could not take this request (HTTP " + status + "): nothing was done";
        };
    }

    /** Jetty's error pages are HTML and name Jetty; a client of this API reads one JSON sentence instead. */
    private static final class JsonErrors extends ErrorHandler {
        @Override
        protected void generateResponse(Request request, Response response, int code, String message,
                Throwable cause, Callback callback) throws IOException {
            headers((k, v) -> response.getHeaders().put(k, v), true);
            response.getHeaders().put(HttpHeader.CONTENT_TYPE, "application/json");
            byte[] body = ApiJson.MAPPER.writeValueAsBytes(new Views.ErrorView(sentence(code), null));
            response.write(true, ByteBuffer.wrap(body), callback);
        }

        @Override
        public ByteBuffer badMessageError(int status, String reason, org.eclipse.jetty.http.HttpFields.Mutable fields) {
            headers(fields::put, true);
            fields.put(HttpHeader.CONTENT_TYPE, "application/json");
            try {
                return ByteBuffer.wrap(ApiJson.MAPPER.writeValueAsBytes(new Views.ErrorView(sentence(status), null)));
            } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
                return ByteBuffer.allocate(0); // a record of one string always writes
            }
        }
    }
}
