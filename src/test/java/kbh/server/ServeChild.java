package kbh.server;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A real {@code kbh serve} in a JVM of its own (this test JVM's class path), which a test can kill with SIGKILL:
 * its port, its one-time manager secret if it printed one, and what it printed.
 */
public final class ServeChild implements AutoCloseable {
    public final Process process;
    public final int port;
    public final String secret;
    private final StringBuilder output = new StringBuilder();

    /** Starts {@code kbh serve ARGS} and waits until it listens (a minute at most). */
    public ServeChild(List<String> serveArgs) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-cp", System.getProperty("java.class.path"),
                "-Dkbh.home=" + System.getProperty("kbh.home", "."), "kbh.cli.Kbh", "serve"));
        cmd.addAll(serveArgs);
        process = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        BufferedReader out = new BufferedReader(new InputStreamReader(process.getInputStream(),
                StandardCharsets.UTF_8));
        CompletableFuture<Integer> listening = new CompletableFuture<>();
        Thread reader = new Thread(() -> {
            try {
                String line;
                while ((line = out.readLine()) != null) {
                    synchronized (output) {
                        output.append(line).append('\n');
                    }
                    Matcher m = Pattern.compile("listening on port (\\d+)").matcher(line);
                    if (m.find()) {
                        listening.complete(Integer.parseInt(m.group(1)));
                    }
                }
            } catch (java.io.IOException e) {
                // the process was killed
            }
            listening.completeExceptionally(new IllegalStateException("kbh serve ended: " + output()));
        }, "child-output");
        reader.setDaemon(true);
        reader.start();
        port = listening.get(60, TimeUnit.SECONDS);
        Matcher s = Pattern.compile("one-time secret (\\S+)").matcher(output());
        secret = s.find() ? s.group(1) : null;
    }

    /** @return what it printed so far */
    String output() {
        synchronized (output) {
            return output.toString();
        }
    }

    /** The same HTTP helpers as the in-process server, on the child's port. */
    public TestServer.Reply call(String method, String path, String token, String body) throws Exception {
        return call(port, method, path, token, body);
    }

    static TestServer.Reply call(int port, String method, String path, String token, String body) throws Exception {
        var b = java.net.http.HttpRequest.newBuilder(java.net.URI.create("http://127.0.0.1:" + port + path))
                .timeout(java.time.Duration.ofSeconds(30));
        if (token != null) {
            b.header("Authorization", "Bearer " + token);
        }
        if (body != null) {
            b.header("Content-Type", "application/json"); // a log-in must say it is JSON
        }
        b.method(method, body == null ? java.net.http.HttpRequest.BodyPublishers.noBody()
                : java.net.http.HttpRequest.BodyPublishers.ofString(body));
        var resp = java.net.http.HttpClient.newHttpClient().send(b.build(),
                java.net.http.HttpResponse.BodyHandlers.ofString());
        return new TestServer.Reply(resp.statusCode(), resp.body().isEmpty() ? null
                : TestServer.JSON.readTree(resp.body()), resp.body());
    }

    /** SIGKILL: the process gets no chance to close anything. */
    public void kill() throws InterruptedException {
        process.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
    }

    @Override
    public void close() throws Exception {
        kill();
    }
}
