package kbh.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import kbh.planner.PolicyLoadException;
import kbh.util.KbhHome;

/**
 * One side of {@code kbh diff}: a {@code kbh diff-planner} child JVM of the same class path, with its folder
 * loaded. Its output is read as it comes, on a thread of its own, so that it never blocks on a full pipe while the
 * parent waits for the other side; its standard error is kept (the last lines) to say why it ended.
 */
final class PlannerChild implements AutoCloseable {
    /** Bound of a child's start: a JVM and SWI-Prolog loading the folder, beside the other child, on a busy machine. */
    static final Duration START = Duration.ofSeconds(120);
    /** Allowance beyond --time-limit for one answer: the child's own work, a garbage collection, a busy machine. */
    static final Duration ANSWER_SLACK = Duration.ofSeconds(30);
    /** How many lines of the child's standard error a failure quotes. */
    private static final int ERR_LINES = 20;
    /** Put on the queue when the child's output ends. */
    private static final String END = new String("end of output");

    private final String label;
    private final Path dir;
    private final Process process;
    private final BlockingQueue<String> lines = new LinkedBlockingQueue<>();
    private final Deque<String> errTail = new ArrayDeque<>();
    private final Thread errReader;

    private PlannerChild(String label, Path dir, Process process) {
        this.label = label;
        this.dir = dir;
        this.process = process;
        daemon("diff-" + label + "-out", this::readOut);
        this.errReader = daemon("diff-" + label + "-err", this::readErr);
    }

    /**
     * Starts the child and returns at once: the two sides load their folders at the same time.
     *
     * @param label "A" or "B", as the report names the folder
     */
    static PlannerChild start(String label, Path dir, long timeLimitMs) throws IOException {
        List<String> cmd = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Dkbh.home=" + KbhHome.get(), "-cp", System.getProperty("java.class.path"), Kbh.class.getName(),
                "diff-planner", "--kb", dir.toAbsolutePath().toString(), "--time-limit", Long.toString(timeLimitMs));
        return new PlannerChild(label, dir, new ProcessBuilder(cmd).start());
    }

    /** @return "folder B (src/main/prolog/office)", as messages name this side */
    String name() {
        return "folder " + label + " (" + dir + ")";
    }

    /**
     * @param within how long to wait for it
     * @param what what the line answers, for the message when none comes: "set 17"
     * @return the next line the child writes
     * @throws PolicyLoadException when the child ended with an error of its own, as kbh says it: a folder that does
     *     not load is named with its file and line
     * @throws Failure when the child ended or gave no line in time (it is then stopped)
     */
    String next(Duration within, String what) {
        String line;
        try {
            line = lines.poll(within.toMillis(), TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new Failure("kbh diff was interrupted while " + name() + " planned " + what);
        }
        if (line == null) {
            close();
            throw new Failure(name() + " gave no answer to " + what + " within " + within.toSeconds()
                    + " s: its planner hangs (a policy that loops past --time-limit in a way SWI-Prolog cannot stop?)"
                    + "; stopped it");
        }
        if (line != END) {
            return line;
        }
        int code = exitCode();
        try {
            errReader.join(TimeUnit.SECONDS.toMillis(10)); // its last words come after its output ended
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        List<String> err = errLines();
        // A folder that does not load: the child's own "kbh: ..." line names the file and line, and the indented
        // lines after it the other errors (Kbh.handle); log lines (the loader's style warnings) may come before.
        int at = 0;
        while (at < err.size() && !err.get(at).startsWith("kbh: ")) {
            at++;
        }
        if (code == ExitCodes.BAD_INPUT && at < err.size()) {
            List<String> more = err.subList(at + 1, err.size()).stream().takeWhile(l -> l.startsWith("  "))
                    .map(String::strip).toList();
            throw new PolicyLoadException(name() + ": " + err.get(at).substring("kbh: ".length()), more);
        }
        throw new Failure(name() + "'s planner ended (exit " + code + ") before it answered " + what
                + (err.isEmpty() ? "" : ": " + String.join(" | ", err)));
    }

    /** Sends the cases, on a thread of its own (the child answers while it reads), then ends the child's input. */
    void send(List<String> caseLines) {
        daemon("diff-" + label + "-in", () -> {
            try (Writer w = new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8)) {
                for (String l : caseLines) {
                    w.write(l);
                    w.write('\n');
                }
            } catch (IOException e) {
                // The child ended; next() says why.
            }
        });
    }

    /** Stops the child if it still runs. */
    @Override
    public void close() {
        process.destroyForcibly();
    }

    private int exitCode() {
        try {
            if (process.waitFor(10, TimeUnit.SECONDS)) {
                return process.exitValue();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        close();
        return -1;
    }

    private List<String> errLines() {
        synchronized (errTail) {
            return new ArrayList<>(errTail);
        }
    }

    private void readOut() {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(),
                StandardCharsets.UTF_8))) {
            for (String l; (l = r.readLine()) != null; ) {
                lines.add(l);
            }
        } catch (IOException e) {
            // the child ended
        } finally {
            lines.add(END);
        }
    }

    private void readErr() {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getErrorStream(),
                StandardCharsets.UTF_8))) {
            for (String l; (l = r.readLine()) != null; ) {
                synchronized (errTail) {
                    if (errTail.size() == ERR_LINES) {
                        errTail.removeFirst();
                    }
                    errTail.addLast(l);
                }
            }
        } catch (IOException e) {
            // the child ended
        }
    }

    private static Thread daemon(String name, Runnable r) {
        Thread t = new Thread(r, name);
        t.setDaemon(true);
        t.start();
        return t;
    }

    /** The diff cannot go on: a child ended, hung or answered nonsense; the message says which and why. */
    static final class Failure extends RuntimeException {
        Failure(String message) {
            super(message);
        }
    }
}
