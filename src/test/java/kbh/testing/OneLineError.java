package kbh.testing;

import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import java.util.regex.Pattern;

/**
 * The property every reader of a person's input must have: it ends within a
 * time bound, either with a result or with the user-error exception its layer
 * uses, whose message is one line in words, naming the input, with no Java
 * class name, stack text or {@code null} in it. Anything else (another
 * exception, an Error, a hang) fails the try.
 */
public final class OneLineError {
    /** Qualified class names (java.lang.Foo, kbh.world.Box), the tell-tale of an exception's text reaching a user. */
    private static final Pattern CLASS_NAME = Pattern.compile("\\b(java|javax|jdk|sun|kbh|org|com|net)\\.[a-z]\\w*"
            + "(\\.\\w+)*\\.[A-Z]\\w*");
    /** Texts Java's own exceptions say. */
    private static final Pattern JAVA_TEXT = Pattern.compile("\\b\\w*(Exception|Error)\\b|\\tat |For input string"
            + "|Cannot invoke|out of bounds for length|Index \\d+ out of bounds|\\bnull\\b");

    private OneLineError() {
    }

    /** What a reader ended with: its result, or the user error it threw. */
    public record Outcome<T>(T result, RuntimeException error) {
        /** @return true when the reader accepted the input */
        public boolean accepted() {
            return error == null;
        }
    }

    /**
     * Runs a reader on its own thread and waits at most {@code limit} for it.
     *
     * @param input the text the reader was given, so that words it contains (a person called "null") are allowed
     * @param userError the exception type of the reader's layer for bad input
     * @return the outcome
     * @throws AssertionError when the reader hangs, throws anything else, or says more or other than one line
     */
    public static <T> Outcome<T> expect(Duration limit, String input, Class<? extends RuntimeException> userError,
            Callable<T> reader) {
        AtomicReference<Object> done = new AtomicReference<>();
        Thread t = new Thread(() -> {
            try {
                done.set(new Outcome<>(reader.call(), null));
            } catch (Throwable e) {
                done.set(e);
            }
        }, "fuzzed-reader");
        t.setDaemon(true);
        t.start();
        try {
            t.join(limit.toMillis());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new AssertionError("interrupted while waiting for the reader", e);
        }
        Object r = done.get();
        if (r == null) {
            throw new AssertionError("the reader did not end within " + limit.toMillis() + " ms");
        }
        if (r instanceof Outcome<?> o) {
            @SuppressWarnings("unchecked")
            Outcome<T> ok = (Outcome<T>) o;
            return ok;
        }
        Throwable e = (Throwable) r;
        if (!userError.isInstance(e)) {
            throw new AssertionError("expected a result or a " + userError.getSimpleName() + ", got " + e, e);
        }
        assertOneLine(e.getMessage(), input);
        return new Outcome<>(null, (RuntimeException) e);
    }

    /**
     * @param message what a person is told
     * @param input what they gave, or "" when it does not matter
     * @throws AssertionError when the message is empty, more than one line, or holds Java's own text
     */
    public static void assertOneLine(String message, String input) {
        if (message == null || message.isBlank()) {
            throw new AssertionError("the error says nothing: '" + message + "'");
        }
        if (message.chars().anyMatch(c -> c == '\n' || c == '\r' || c == 0x85 || c == 0x2028 || c == 0x2029)) {
            throw new AssertionError("the error is more than one line: " + escaped(message));
        }
        var java = JAVA_TEXT.matcher(message);
        while (java.find()) {
            if (!input.contains(java.group())) {
                throw new AssertionError("the error holds Java's text '" + java.group() + "': " + escaped(message));
            }
        }
        var name = CLASS_NAME.matcher(message);
        while (name.find()) {
            if (!input.contains(name.group())) {
                throw new AssertionError("the error names a Java class '" + name.group() + "': " + escaped(message));
            }
        }
    }

    private static String escaped(String s) {
        StringBuilder b = new StringBuilder();
        s.codePoints().limit(2_000).forEach(c -> b.append(c < 0x20 || c == 0x85 || c == 0x2028 || c == 0x2029
                ? String.format("\\u%04x", c) : Character.toString(c)));
        return b.toString();
    }
}
