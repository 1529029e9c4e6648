package kbh.hri;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import kbh.cli.ConsoleCommand;
import picocli.CommandLine;

/** Runs {@code kbh console} in-process on a typed script and keeps what it printed. */
public final class ConsoleRun {
    public final int exitCode;
    public final String output;
    public final List<String> lines;

    private ConsoleRun(int exitCode, String output) {
        this.exitCode = exitCode;
        this.output = output;
        this.lines = Arrays.asList(output.split("\\R"));
    }

    /** @param script the commands, one a line, as a person would type them */
    public static ConsoleRun run(String script, String... args) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        var in = new ByteArrayInputStream(script.getBytes(StandardCharsets.UTF_8));
        int code = new CommandLine(new ConsoleCommand(in, out)).execute(args);
        return new ConsoleRun(code, bytes.toString(StandardCharsets.UTF_8));
    }

    /** @return the lines printed after the command line "kbh> typed" and before the next prompt */
    public List<String> answerTo(String typed) {
        int i = lines.indexOf("kbh> " + typed);
        if (i < 0) {
            throw new AssertionError("never typed '" + typed + "' in:\n" + output);
        }
        List<String> out = new ArrayList<>();
        for (int j = i + 1; j < lines.size() && !lines.get(j).startsWith("kbh> "); j++) {
            out.add(lines.get(j));
        }
        return out;
    }

    /** @return the index of the first line containing text, after line from; fails when there is none */
    int indexOf(String text, int from) {
        for (int i = from; i < lines.size(); i++) {
            if (lines.get(i).contains(text)) {
                return i;
            }
        }
        throw new AssertionError("no line with '" + text + "' after line " + from + " in:\n" + output);
    }
}
