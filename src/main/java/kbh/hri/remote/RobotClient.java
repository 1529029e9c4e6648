package kbh.hri.remote;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;
import java.util.stream.Stream;

/**
 * The HRI panel's end of the network link to {@code kbh serve}
 * (docs/openapi.yaml): JSON calls with the session's bearer token, and the
 * event stream read on a thread of its own.
 */
public final class RobotClient {
    private static final ObjectMapper JSON = new ObjectMapper();

    private final URI base;
    private final HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
    private volatile String token;

    /** @param base e.g. http://127.0.0.1:8080 */
    public RobotClient(URI base) {
        this.base = base;
    }

    /** @return the server's address */
    public URI base() {
        return base;
    }

    /** @return a new empty array */
    public static com.fasterxml.jackson.databind.node.ArrayNode array() {
        return JSON.createArrayNode();
    }

    /** @return the new object node, for a request body */
    public static ObjectNode object() {
        return JSON.createObjectNode();
    }

    /** Logs in and keeps the token for the calls that follow. */
    public JsonNode login(String user, String secret) {
        JsonNode r = post("/api/login", object().put("user", user).put("secret", secret));
        token = r.get("token").asText();
        return r;
    }

    /** Ends the session (quietly when the server has gone). */
    public void logout() {
        if (token != null) {
            try {
                post("/api/logout", null);
            } catch (RemoteException e) {
                // the server forgets the token when it stops anyway
            }
            token = null;
        }
    }

    /** @return true once logged in */
    public boolean loggedIn() {
        return token != null;
    }

    public JsonNode get(String path) {
        return send(request(path).GET().build());
    }

    /** @return the server's answer to a GET, read as the type; a server whose answer does not fit is named */
    public <T> T get(String path, Class<T> type) {
        JsonNode body = get(path);
        try {
            return JSON.treeToValue(body, type);
        } catch (IOException | IllegalArgumentException e) {
            throw new RemoteException(0, "the server at " + base + " answered " + path + " in a form this console does"
                    + " not read: is it another version of kbh?");
        }
    }

    public JsonNode post(String path, JsonNode body) {
        return send(request(path).header("Content-Type", "application/json")
                .POST(body == null ? HttpRequest.BodyPublishers.noBody()
                        : HttpRequest.BodyPublishers.ofString(body.toString())).build());
    }

    private HttpRequest.Builder request(String path) {
        HttpRequest.Builder b = HttpRequest.newBuilder(base.resolve(path)).timeout(Duration.ofSeconds(30));
        return token == null ? b : b.header("Authorization", "Bearer " + token);
    }

    private JsonNode send(HttpRequest r) {
        HttpResponse<String> resp;
        try {
            resp = http.send(r, HttpResponse.BodyHandlers.ofString());
        } catch (IOException e) {
            throw new RemoteException(0, "the server at " + base + " does not answer (" + e.getClass().getSimpleName()
                    + "): is kbh serve running there?");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new RemoteException(0, "interrupted while waiting for the server");
        }
        JsonNode body = parse(resp.body());
        if (resp.statusCode() >= 300) {
            String why = body != null && body.hasNonNull("error") ? body.get("error").asText()
                    : "the server answered " + resp.statusCode();
            throw new RemoteException(resp.statusCode(), why);
        }
        return body;
    }

    private static JsonNode parse(String text) {
        if (text == null || text.isEmpty()) {
            return JSON.nullNode();
        }
        try {
            return JSON.readTree(text);
        } catch (IOException e) {
            return JSON.nullNode();
        }
    }

    /**
     * Follows the event stream: each event the session may see goes to the listener, on a thread of the
     * stream's own, until the returned handle is closed or the server ends the stream.
     *
     * @param ended called with why when the stream ends without being closed here
     */
    public AutoCloseable events(Consumer<JsonNode> listener, Consumer<String> ended) {
        HttpRequest r = HttpRequest.newBuilder(base.resolve("/api/events"))
                .header("Authorization", "Bearer " + token).header("Accept", "text/event-stream").build();
        CompletableFuture<HttpResponse<Stream<String>>> f = http.sendAsync(r, HttpResponse.BodyHandlers.ofLines());
        boolean[] closed = {false};
        f.whenComplete((resp, failure) -> {
            if (failure != null || resp.statusCode() != 200) {
                if (!closed[0]) {
                    ended.accept("the event stream could not be opened"
                            + (resp == null ? "" : " (the server answered " + resp.statusCode() + ")"));
                }
                return;
            }
            Thread t = new Thread(() -> {
                try (Stream<String> lines = resp.body()) {
                    // Only the data of timeline events ("event: event"); a "changed" or "lost" frame says only
                    // that something happened (the console's status asks the server when it is said).
                    String[] name = {"event"};
                    lines.forEach(l -> {
                        if (l.startsWith("event:")) {
                            name[0] = l.substring(6).trim();
                        } else if (l.isEmpty()) {
                            name[0] = "event";
                        } else if (l.startsWith("data:") && name[0].equals("event")) {
                            listener.accept(parse(l.substring(5).trim()));
                        }
                    });
                } catch (UncheckedIOException e) {
                    // closed here, or the server went away: said below
                }
                if (!closed[0]) {
                    ended.accept("the server ended the event stream (it stopped, or the session ended: it expired,"
                            + " was logged out elsewhere, or the account got a new secret)");
                }
            }, "hri-event-stream");
            t.setDaemon(true);
            t.start();
        });
        return () -> {
            closed[0] = true;
            f.thenAccept(resp -> resp.body().close());
            f.cancel(true);
        };
    }
}
