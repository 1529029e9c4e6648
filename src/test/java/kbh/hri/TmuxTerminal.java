package kbh.hri;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/**
 * A real pseudo-terminal with a real terminal emulator: a detached tmux session of a given size runs a
 * command; keys are sent as a person types them and the screen is read back as tmux draws it (with
 * its scroll-back), so escape sequences that garble a screen garble this one too.
 */
public final class TmuxTerminal implements AutoCloseable {
    private final String socket;

    private TmuxTerminal(String socket) {
        this.socket = socket;
    }

    /** Starts {@code command} in a new tmux server of its own (socket name), columns x rows. */
    public static TmuxTerminal start(Path dir, int columns, int rows, List<String> command) throws Exception {
        String socket = "kbh-test-" + ProcessHandle.current().pid() + "-" + System.nanoTime();
        TmuxTerminal t = new TmuxTerminal(socket);
        // The command goes into a script: a test classpath is longer than tmux takes on its command line.
        StringBuilder line = new StringBuilder("cd " + quote(dir.toString()) + " &&");
        for (String c : command) {
            line.append(' ').append(quote(c));
        }
        line.append("\necho \"EXIT=$?\"\nsleep 600\n");
        Path script = dir.resolve("run.sh");
        java.nio.file.Files.writeString(script, line.toString());
        t.tmux("-f", "/dev/null", "new-session", "-d", "-x", String.valueOf(columns), "-y", String.valueOf(rows),
                "sh " + quote(script.toString()));
        t.tmux("set-option", "-g", "history-limit", "5000");
        return t;
    }

    private static String quote(String s) {
        return "'" + s.replace("'", "'\\''") + "'";
    }

    /** Types text as keys (no Enter). */
    public void type(String text) throws Exception {
        tmux("send-keys", "-l", text);
    }

    /** Presses a key by tmux's name: Enter, C-c, C-d. */
    public void press(String key) throws Exception {
        tmux("send-keys", key);
    }

    public void typeLine(String text) throws Exception {
        type(text);
        press("Enter");
    }

    /** @return every row of the screen and its scroll-back, trailing blanks trimmed */
    public List<String> rows() throws Exception {
        String out = tmux("capture-pane", "-p", "-S", "-5000");
        List<String> rows = new ArrayList<>();
        for (String r : out.split("\n", -1)) {
            rows.add(r.stripTrailing());
        }
        while (!rows.isEmpty() && rows.get(rows.size() - 1).isEmpty()) {
            rows.remove(rows.size() - 1);
        }
        return rows;
    }

    /** @return the visible screen only, blank rows kept */
    List<String> screen() throws Exception {
        return List.of(tmux("capture-pane", "-p").split("\n", -1));
    }

    /** @return the cursor's row and column on the visible screen */
    int[] cursor() throws Exception {
        String[] yx = tmux("display-message", "-p", "#{cursor_y} #{cursor_x}").trim().split(" ");
        return new int[] {Integer.parseInt(yx[0]), Integer.parseInt(yx[1])};
    }

    /** Waits until the screen's text satisfies the condition; fails naming what was awaited. */
    public String awaitText(String what, Predicate<String> condition, long timeoutSeconds) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(timeoutSeconds);
        String text = "";
        while (System.nanoTime() < end) {
            text = String.join("\n", rows());
            if (condition.test(text)) {
                return text;
            }
            Thread.sleep(100);
        }
        throw new AssertionError("the terminal never showed " + what + " within " + timeoutSeconds + " s; it shows:\n"
                + text);
    }

    public String awaitText(String needle, long timeoutSeconds) throws Exception {
        return awaitText("'" + needle + "'", t -> t.contains(needle), timeoutSeconds);
    }

    private String tmux(String... args) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(List.of("tmux", "-L", socket));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(10, TimeUnit.SECONDS) || p.exitValue() != 0) {
            throw new IOException("tmux " + String.join(" ", args) + " failed: " + out);
        }
        return out;
    }

    @Override
    public void close() throws Exception {
        try {
            tmux("kill-server");
        } catch (IOException e) {
            // the server has gone already
        }
    }
}
