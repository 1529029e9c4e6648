package kbh.hri;

import java.io.IOError;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.Semaphore;
import org.jline.reader.Candidate;
import org.jline.reader.Completer;
import org.jline.reader.EndOfFileException;
import org.jline.reader.LineReader;
import org.jline.reader.ParsedLine;
import org.jline.reader.UserInterruptException;
import org.jline.terminal.Terminal;
import org.jline.terminal.TerminalBuilder;

/**
 * The HRI Panel on a real terminal (JLine): line editing, history, tab
 * completion of commands, people and places.
 *
 * <p>One writer: the keyboard thread is always reading a line, so the prompt
 * and what is typed stay on screen while a command runs (a {@code wait}), and
 * every reply, robot event and status change is printed above that line under
 * the reader's lock. The status is the prompt's first row. Lines typed while a
 * command runs wait in a queue and run after it, in order.
 */
public final class TerminalConsoleIo implements ConsoleIo {
    private static final String PROMPT = "kbh> ";

    private final Terminal terminal;
    private final KbhLineReader reader;
    private final Thread console;
    private final Thread keyboard;
    private final BlockingQueue<Input> lines = new LinkedBlockingQueue<>();
    private final BlockingQueue<Input> secrets = new LinkedBlockingQueue<>();
    /** Released by the console thread when it wants input again after an end of input (Ctrl-D). */
    private final Semaphore readAfterEnd = new Semaphore(0);
    private volatile CompletionWords words = (c, i) -> List.of();
    private volatile String status = "";
    /** The prompt of a secret asked for; null while commands are read. */
    private volatile String pendingSecret;
    /** True while the console thread waits for a line: a Ctrl-C then only clears what is typed. */
    private volatile boolean consoleIdle = true;
    private volatile boolean closed;

    /** A line read, or the end of input (Ctrl-D on an empty line). */
    private record Input(String text) {
        static final Input END = new Input(null);
    }

    private TerminalConsoleIo(Terminal terminal) {
        this.terminal = terminal;
        this.console = Thread.currentThread();
        this.reader = new KbhLineReader(terminal, Map.of(LineReader.HISTORY_FILE,
                Path.of(System.getProperty("user.home"), ".kbh_history")));
        reader.setCompleter(new WordCompleter());
        this.keyboard = new Thread(this::readKeys, "hri-keyboard");
        keyboard.setDaemon(true);
    }

    /** @return a terminal console, or null when the system terminal is a dumb one (use plain lines then) */
    public static TerminalConsoleIo open() {
        try {
            Terminal t = TerminalBuilder.builder().system(true).dumb(true).build();
            if (Terminal.TYPE_DUMB.equals(t.getType()) || Terminal.TYPE_DUMB_COLOR.equals(t.getType())) {
                t.close();
                return null;
            }
            return new TerminalConsoleIo(t);
        } catch (IOException e) {
            return null;
        }
    }

    /** The keyboard thread: reads line after line until the console closes. */
    private void readKeys() {
        while (!closed) {
            String secretPrompt = pendingSecret;
            String input = secretPrompt != null ? secretPrompt : PROMPT;
            reader.beginRead(input, secretPrompt != null);
            try {
                String text = secretPrompt != null ? reader.readLine(secretPrompt, '*')
                        : reader.readLine(escape(KbhLineReader.promptText(status, PROMPT)));
                boolean secret = reader.readWasSecret();
                if (secret) {
                    pendingSecret = null; // the secret is read: the next line is a command again
                }
                (secret ? secrets : lines).add(new Input(text));
            } catch (UserInterruptException e) {
                interrupted();
            } catch (EndOfFileException e) {
                (reader.readWasSecret() ? secrets : lines).add(Input.END);
                readAfterEnd.acquireUninterruptibly(); // a closed terminal would end every read at once
            } catch (IOError | IllegalStateException e) {
                if (!closed) {
                    lines.add(Input.END); // the terminal went away: the console ends as at the end of input
                }
                return;
            }
        }
    }

    /** Ctrl-C: stops what the console is doing (a wait); at the prompt it only clears the line. */
    private void interrupted() {
        if (consoleIdle) {
            println("(Ctrl-C clears the line; say quit to leave)");
        } else {
            console.interrupt();
        }
    }

    /** JLine expands %-sequences in a prompt; the status says "55 %". */
    private static String escape(String prompt) {
        return prompt.replace("%", "%%");
    }

    @Override
    public String readLine() {
        return take(lines);
    }

    @Override
    public String readSecret(String prompt) {
        startKeyboard();
        pendingSecret = prompt;
        try {
            // The keyboard thread is already reading the next command: turn that read into the secret's.
            while (!reader.maskCurrentRead(prompt)) {
                if (!secrets.isEmpty()) {
                    break;
                }
                if (!keyboard.isAlive()) {
                    return null; // the terminal has gone: nobody can type the secret
                }
                sleepBriefly();
            }
            return take(secrets);
        } finally {
            pendingSecret = null;
        }
    }

    private String take(BlockingQueue<Input> queue) {
        startKeyboard();
        consoleIdle = true;
        try {
            while (true) {
                try {
                    Input in = queue.take();
                    if (in == Input.END) {
                        readAfterEnd.release();
                    }
                    return in.text();
                } catch (InterruptedException e) {
                    // A Ctrl-C that arrived as a command ended: it was meant for that command, not for this read.
                }
            }
        } finally {
            consoleIdle = false;
        }
    }

    private synchronized void startKeyboard() {
        if (!keyboard.isAlive() && !closed) {
            keyboard.start();
        }
    }

    private static void sleepBriefly() {
        try {
            Thread.sleep(5);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void println(String line) {
        reader.printAbove(line);
    }

    @Override
    public void event(String line) {
        reader.printAbove(line);
    }

    @Override
    public void status(String line) {
        int width = Math.max(20, terminal.getWidth() - 1);
        String shown = line.length() > width ? line.substring(0, width) : line;
        if (!shown.equals(status)) {
            status = shown;
            reader.showStatus(shown);
        }
    }

    @Override
    public boolean interactive() {
        return true;
    }

    @Override
    public void setCompletion(CompletionWords words) {
        this.words = words;
    }

    @Override
    public void close() {
        closed = true;
        reader.clearInput();
        try {
            reader.getHistory().save();
        } catch (IOException e) {
            // History is a convenience: a full disk must not hide the console's last words.
        }
        try {
            terminal.close();
        } catch (IOException e) {
            // Closing the terminal only restores its mode; nothing is lost if it fails.
        }
    }

    /** First word: the commands; later words: what the console says fits that argument. */
    private final class WordCompleter implements Completer {
        @Override
        public void complete(LineReader r, ParsedLine line, List<Candidate> out) {
            List<String> options = new ArrayList<>();
            if (line.wordIndex() == 0) {
                options.addAll(ConsoleCommands.NAMES);
            } else {
                String command = ConsoleCommands.canonical(line.words().get(0));
                if (command != null) {
                    options.addAll(words.candidates(command, line.wordIndex() - 1));
                }
            }
            for (String o : options) {
                out.add(new Candidate(o));
            }
        }
    }
}
