package kbh.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import kbh.bench.ApiBenchmark.Failure;
import kbh.util.KbhHome;

/**
 * A {@code kbh serve} child process on a fresh data folder, started from the jar this code runs from. Its stdout is
 * read as it comes, for the port and the manager's one-time secret; its stderr goes to a file beside the data
 * folder, so that a failure can quote both.
 */
final class ServeProcess implements AutoCloseable {
    /** Bound of a server's start, until it says it listens (SWI-Prolog loads the Policy-Base first). */
    static final long START_SECONDS = 90;
    /** Bound of a server's orderly stop after SIGTERM, before it is killed. */
    static final long STOP_SECONDS = 10;

    private static final Pattern PORT = Pattern.compile("listening on port (\\d+)");
    private static final Pattern SECRET = Pattern.compile("the one-time secret (\\S+)");

    private final String label;
    private final Process process;
    private final Path data;
    private final Path stderr;
    private final PrintWriter progress;
    private final List<String> stdout = new CopyOnWriteArrayList<>();
    private final CountDownLatch listening = new CountDownLatch(1);
    private volatile int port;
    private volatile String secret;
    private boolean closed;

    private ServeProcess(String label, Process process, Path data, Path stderr, PrintWriter progress) {
        this.label = label;
        this.process = process;
        this.data = data;
        this.stderr = stderr;
        this.progress = progress;
        Thread t = new Thread(this::readStdout, "bench-server-stdout");
        t.setDaemon(true);
        t.start();
    }

    /**
     * @return the jar this code was loaded from: the server is started from it, so it runs the same build
     * @throws Failure when this code does not run from a jar
     */
    static Path runningJar() {
        Path p;
        try {
            p = Path.of(ServeProcess.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        } catch (URISyntaxException | SecurityException | NullPointerException e) {
            throw new Failure("kbh bench api cannot tell where it runs from (" + e + "); it starts the server as"
                    + " java -jar kbh.jar serve: run it as java -jar target/kbh.jar bench api", true);
        }
        if (!Files.isRegularFile(p) || !p.getFileName().toString().endsWith(".jar")) {
            throw new Failure("kbh bench api starts the server as java -jar kbh.jar serve, but it runs from " + p
                    + ", which is not a jar: build it (mvn -Dmaven.test.skip=true package) and run"
                    + " java -jar target/kbh.jar bench api", true);
        }
        return p;
    }

    /**
     * Starts {@code java -jar JAR serve --port 0 --data FRESH --speed 1} and returns at once; the caller registers
     * the process for cleanup before it waits in {@link #awaitListening()}, so that a start that hangs is stopped too.
     *
     * @param label names the server in messages and in its temporary folder
     */
    static ServeProcess launch(Path jar, String label, PrintWriter progress) throws IOException {
        Path data = Files.createTempDirectory("kbh-bench-api-" + label + "-");
        Path err = data.resolveSibling(data.getFileName() + ".stderr");
        List<String> cmd = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Dkbh.home=" + KbhHome.get(), "-jar", jar.toString(), "serve", "--port", "0", "--data",
                data.toString(), "--speed", "1");
        progress.printf(Locale.ROOT, "bench api: starting the %s server: %s%n", label, String.join(" ", cmd));
        progress.flush();
        Process p = new ProcessBuilder(cmd).redirectError(err.toFile()).start();
        return new ServeProcess(label, p, data, err, progress);
    }

    private void readStdout() {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(),
                StandardCharsets.UTF_8))) {
            for (String line; (line = r.readLine()) != null; ) {
                stdout.add(line);
                Matcher m = SECRET.matcher(line);
                if (m.find()) {
                    secret = m.group(1);
                }
                m = PORT.matcher(line);
                if (m.find()) {
                    port = Integer.parseInt(m.group(1));
                    listening.countDown();
                }
            }
        } catch (IOException e) {
            // the process ended
        } finally {
            // also when it ended without listening: awaitListening then says so instead of waiting out its bound
            listening.countDown();
        }
    }

    /** Waits up to {@link #START_SECONDS} until the server says it listens and has shown the manager's secret. */
    void awaitListening() throws InterruptedException {
        if (!listening.await(START_SECONDS, TimeUnit.SECONDS)) {
            throw failure("the " + label + " server did not say it listens within " + START_SECONDS + " s", true);
        }
        if (port == 0) {
            process.waitFor(5, TimeUnit.SECONDS);
            throw failure("the " + label + " server ended before it listened"
                    + (process.isAlive() ? "" : " (exit code " + process.exitValue() + ")"), true);
        }
        if (secret == null) {
            throw failure("the " + label + " server showed no one-time secret for manager: is its data folder "
                    + data + " not fresh?", true);
        }
        progress.printf(Locale.ROOT, "bench api: the %s server listens on port %d (pid %d)%n", label, port,
                process.pid());
        progress.flush();
    }

    /** @return the one-time secret a fresh data folder gives the manager account */
    String managerSecret() {
        return secret;
    }

    URI uri(String path) {
        return URI.create("http://127.0.0.1:" + port + path);
    }

    /** @throws Failure when the answer's status is not the expected one */
    void expect(HttpResponse<String> r, int status, String what) {
        if (r.statusCode() != status) {
            throw failure(what + " answered " + r.statusCode() + " (not " + status + "): " + r.body());
        }
    }

    /** @return a failure of the server's making, not the environment's */
    Failure failure(String message) {
        return failure(message, false);
    }

    /** @return a failure whose message ends with the server's exit code and the last lines of its output */
    Failure failure(String message, boolean environment) {
        StringBuilder b = new StringBuilder(message);
        b.append(process.isAlive() ? "" : " [the " + label + " server has ended, exit code "
                + process.exitValue() + "]");
        List<String> out = List.copyOf(stdout);
        if (!out.isEmpty()) {
            b.append("\n  the ").append(label).append(" server's stdout (last lines):");
            out.subList(Math.max(0, out.size() - 10), out.size()).forEach(l -> b.append("\n    ").append(l));
        }
        List<String> err = tail(stderr, 30);
        if (!err.isEmpty()) {
            b.append("\n  its stderr (").append(stderr).append(", last lines):");
            err.forEach(l -> b.append("\n    ").append(l));
        }
        return new Failure(b.toString(), environment);
    }

    /** Deletes the data folder and the stderr file (after a run that went well; a failed run keeps them). */
    void delete() {
        try (Stream<Path> files = Files.walk(data)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
            Files.deleteIfExists(stderr);
        } catch (IOException | UncheckedIOException e) {
            progress.println("bench api: could not delete " + data + ": " + e.getMessage());
        }
    }

    /** SIGTERM, then SIGKILL after {@link #STOP_SECONDS}; idempotent, as the shutdown hook may call it again. */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        process.destroy();
        try {
            if (!process.waitFor(STOP_SECONDS, TimeUnit.SECONDS)) {
                progress.printf(Locale.ROOT, "bench api: the %s server (pid %d) did not stop within %d s;"
                        + " killing it%n", label, process.pid(), STOP_SECONDS);
                progress.flush();
                process.descendants().forEach(ProcessHandle::destroyForcibly);
                process.destroyForcibly();
                process.waitFor(5, TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
    }

    private static List<String> tail(Path file, int n) {
        try {
            List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
            return lines.subList(Math.max(0, lines.size() - n), lines.size());
        } catch (IOException | UncheckedIOException e) {
            return List.of();
        }
    }
}
