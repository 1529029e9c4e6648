package kbh.util;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ExecutionException;

/**
 * The sentence a person reads about a failure. KBH's own exceptions carry sentences written for people;
 * Java's own texts ("Cannot invoke java.util.Map.get(Object) ...") are about KBH's code, not about the
 * person's input, so they are named as an internal error, and the details are left to --debug.
 */
public final class Failures {
    private Failures() {
    }

    /** @return one line for a person: the failure's own sentence, or a line naming an internal error */
    public static String describe(Throwable failure) {
        Throwable e = unwrap(failure);
        if (e instanceof UncheckedIOException u) {
            e = u.getCause();
        }
        if (e instanceof IOException io) {
            return Printable.of(TextFiles.why(io));
        }
        String m = e.getMessage();
        if (writtenForPeople(e) && m != null && !m.isBlank()) {
            return Printable.of(m);
        }
        return internal(e);
    }

    /** @return the failure inside the wrappers of futures and executors */
    public static Throwable unwrap(Throwable e) {
        Throwable t = e;
        while ((t instanceof CompletionException || t instanceof ExecutionException) && t.getCause() != null) {
            t = t.getCause();
        }
        return t;
    }

    private static boolean writtenForPeople(Throwable e) {
        // KBH's exceptions, and the argument and state checks KBH throws with its own sentences (thrown
        // from KBH's code: the same classes thrown inside the JDK or a library carry their texts).
        if (e.getClass().getName().startsWith("kbh.")) {
            return true;
        }
        boolean check = e.getClass() == IllegalArgumentException.class || e.getClass() == IllegalStateException.class;
        StackTraceElement[] at = e.getStackTrace();
        return check && (at.length == 0 || at[0].getClassName().startsWith("kbh."));
    }

    private static String internal(Throwable e) {
        StackTraceElement[] at = e.getStackTrace();
        String where = "";
        for (StackTraceElement s : at) {
            if (s.getClassName().startsWith("kbh.")) {
                where = " in " + s.getClassName().substring(s.getClassName().lastIndexOf('.') + 1) + "."
                        + s.getMethodName();
                break;
            }
        }
        return "an internal error in KBH (" + e.getClass().getSimpleName() + where
                + "); run with --debug for the details, and please report it";
    }
}
