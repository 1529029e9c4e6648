package kbh.server;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import kbh.cli.ServeCommand;
import picocli.CommandLine;

/**
 * A real {@code kbh serve} in this JVM, on a free loopback port and a real
 * SQLite data folder, driven through a real HTTP client. One per test class
 * (one Policy-Base per JVM).
 */
public final class TestServer implements AutoCloseable {
    public static final ObjectMapper JSON = new ObjectMapper();

    /** A response: its status and its body as JSON (null when it has none). */
    public record Reply(int status, JsonNode body, String raw) {
    }

    private final ServeCommand serve;
    private final ByteArrayOutputStream output = new ByteArrayOutputStream();
    private final CompletableFuture<Integer> exit;
    private final HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
    public final int port;
    public final String managerSecret;

    /** Starts a server with these extra options (e.g. --speed 20, --world office). */
    public TestServer(Path data, String... options) throws InterruptedException {
        PrintStream out = new PrintStream(output, true, StandardCharsets.UTF_8);
        serve = new ServeCommand(out);
        List<String> args = new ArrayList<>(List.of("--data", data.toString(), "--port", "0"));
        args.addAll(List.of(options));
        CommandLine own = new CommandLine(serve);
        exit = CompletableFuture.supplyAsync(() -> own.execute(args.toArray(new String[0])));
        long deadline = System.currentTimeMillis() + 60_000;
        Matcher m;
        while (!(m = Pattern.compile("listening on port (\\d+)").matcher(output())).find()) {
            if (exit.isDone() || System.currentTimeMillis() > deadline) {
                throw new IllegalStateException("kbh serve did not start: " + output());
            }
            Thread.sleep(20);
        }
        port = Integer.parseInt(m.group(1));
        Matcher s = Pattern.compile("one-time secret (\\S+)").matcher(output());
        managerSecret = s.find() ? s.group(1) : null;
    }

    /** @return the endpoints the running server answers, as "GET /api/plan" */
    public List<String> routes() {
        return serve.routes();
    }

    /** @return everything the server printed */
    public String output() {
        return output.toString(StandardCharsets.UTF_8);
    }

    public URI uri(String path) {
        return URI.create("http://127.0.0.1:" + port + path);
    }

    public Reply get(String path, String token) throws IOException, InterruptedException {
        return send(builder(path, token).GET().build());
    }

    public Reply post(String path, String token, String body) throws IOException, InterruptedException {
        return send(builder(path, token).header("Content-Type", "application/json")
                .POST(body == null ? HttpRequest.BodyPublishers.noBody() : HttpRequest.BodyPublishers.ofString(body))
                .build());
    }

    public Reply put(String path, String token, String body) throws IOException, InterruptedException {
        return send(builder(path, token).header("Content-Type", "application/json")
                .PUT(HttpRequest.BodyPublishers.ofString(body)).build());
    }

    public Reply delete(String path, String token) throws IOException, InterruptedException {
        return send(builder(path, token).DELETE().build());
    }

    private HttpRequest.Builder builder(String path, String token) {
        HttpRequest.Builder b = HttpRequest.newBuilder(uri(path)).timeout(Duration.ofSeconds(30));
        return token == null ? b : b.header("Authorization", "Bearer " + token);
    }

    public Reply send(HttpRequest r) throws IOException, InterruptedException {
        HttpResponse<String> resp = http.send(r, HttpResponse.BodyHandlers.ofString());
        JsonNode body = null;
        if (!resp.body().isEmpty()) {
            try {
                body = JSON.readTree(resp.body());
            } catch (IOException e) {
                body = null;
            }
        }
        return new Reply(resp.statusCode(), body, resp.body());
    }

    /** @return a token for the user, or fails the test */
    public String login(String user, String secret) throws IOException, InterruptedException {
        Reply r = post("/api/login", null, JSON.createObjectNode().put("user", user).put("secret", secret).toString());
        if (r.status() != 200) {
            throw new IllegalStateException("login of " + user + " gave " + r.status() + " " + r.raw());
        }
        return r.body().get("token").asText();
    }

    /** Adds a user through the manager's API and logs them in. */
    public String addAndLogin(String manager, String user, String secret) throws IOException, InterruptedException {
        Reply r = post("/api/users", manager, JSON.createObjectNode().put("user", user).put("secret", secret)
                .toString());
        if (r.status() != 201) {
            throw new IllegalStateException("adding " + user + " gave " + r.status() + " " + r.raw());
        }
        return login(user, secret);
    }

    /** @return the manager's token */
    public String manager() throws IOException, InterruptedException {
        return login("manager", managerSecret);
    }

    public HttpClient http() {
        return http;
    }

    @Override
    public void close() throws Exception {
        serve.stop();
        exit.get(30, java.util.concurrent.TimeUnit.SECONDS);
    }
}
