package kbh.hri;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;

/**
 * The HRI Panel reading plain lines (stdin is a pipe or a file): each command
 * is echoed after a "kbh> " prompt so that a transcript reads like a session.
 */
public final class PlainConsoleIo implements ConsoleIo {
    private final BufferedReader in;
    private final PrintStream out;

    public PlainConsoleIo(InputStream in, PrintStream out) {
        this.in = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
        this.out = out;
    }

    @Override
    public String readLine() {
        try {
            String line = in.readLine();
            if (line != null) {
                println("kbh> " + line);
            }
            return line;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public String readSecret(String prompt) {
        try {
            String line = in.readLine();
            println(prompt + (line == null ? "" : "(not shown)"));
            return line;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public void println(String line) {
        synchronized (out) {
            out.println(line);
            out.flush();
        }
    }

    @Override
    public void event(String line) {
        println(line);
    }

    @Override
    public void status(String line) {
        // A pipe has no status line; progress is part of the status command's answer.
    }

    @Override
    public boolean interactive() {
        return false;
    }

    @Override
    public void close() {
        out.flush();
    }
}
