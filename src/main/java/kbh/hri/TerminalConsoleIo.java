package kbh.hri;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jline.reader.Candidate;
import org.jline.reader.Completer;
import org.jline.reader.EndOfFileException;
import org.jline.reader.LineReader;
import org.jline.reader.LineReaderBuilder;
import org.jline.reader.ParsedLine;
import org.jline.reader.UserInterruptException;
import org.jline.terminal.Terminal;
import org.jline.terminal.TerminalBuilder;
import org.jline.utils.AttributedString;
import org.jline.utils.Status;

/**
 * The HRI Panel on a real terminal (JLine): line editing, history, tab
 * completion of commands, people and places; robot events are printed above
 * the line being typed and the current task shows on a status line.
 */
public final class TerminalConsoleIo implements ConsoleIo {
    private final Terminal terminal;
    private final LineReader reader;
    private final Status statusBar;
    private volatile CompletionWords words = (c, i) -> List.of();
    private String lastStatus = "";

    private TerminalConsoleIo(Terminal terminal) {
        this.terminal = terminal;
        // Ctrl-C outside line editing (during wait) stops the wait instead of killing the robot mid-task.
        Thread console = Thread.currentThread();
        terminal.handle(Terminal.Signal.INT, sig -> console.interrupt());
        this.reader = LineReaderBuilder.builder().terminal(terminal).appName("kbh")
                .completer(new WordCompleter())
                .variable(LineReader.HISTORY_FILE, Path.of(System.getProperty("user.home"), ".kbh_history"))
                .build();
        // Status needs a terminal that can set a scroll region; without one, the progress is in `status`.
        Status s = null;
        try {
            s = Status.getStatus(terminal);
        } catch (RuntimeException e) {
            s = null;
        }
        this.statusBar = s;
        if (s != null) {
            // Reserve the bottom line before anything is printed; drawn later, it overwrote the first prompt.
            s.update(List.of(new AttributedString("")));
        }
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

    @Override
    public String readLine() {
        try {
            return reader.readLine("kbh> ");
        } catch (EndOfFileException e) {
            return null;
        } catch (UserInterruptException e) {
            println("(Ctrl-C clears the line; say quit to leave)");
            return "";
        }
    }

    @Override
    public String readSecret(String prompt) {
        try {
            return reader.readLine(prompt, '*');
        } catch (EndOfFileException | UserInterruptException e) {
            return null;
        }
    }

    @Override
    public void println(String line) {
        synchronized (this) {
            terminal.writer().println(line);
            terminal.writer().flush();
        }
    }

    @Override
    public void event(String line) {
        synchronized (this) {
            reader.printAbove(line);
        }
    }

    @Override
    public void status(String line) {
        synchronized (this) {
            if (statusBar == null || line.equals(lastStatus)) {
                return;
            }
            lastStatus = line;
            int width = Math.max(20, terminal.getWidth() - 1);
            String shown = line.length() > width ? line.substring(0, width) : line;
            statusBar.update(List.of(new AttributedString(shown)));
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
        try {
            if (statusBar != null) {
                statusBar.update(List.of());
            }
            reader.getHistory().save();
            terminal.close();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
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
