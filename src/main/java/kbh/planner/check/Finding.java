package kbh.planner.check;

import java.nio.file.Path;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * One thing {@code kbh check} found wrong in a Policy-Base folder, where a KBA fixes it.
 *
 * @param file the file (absolute), or null for the folder as a whole
 * @param line the line in the file (from 1), 0 when not known
 * @param severity an error (KBH would misbehave) or a warning (probably a slip)
 * @param message what is wrong, in the KBA's words
 */
public record Finding(Path file, int line, Severity severity, String message) {
    /** How bad a finding is: an error fails {@code kbh check} and {@code kbh doctor}; a warning is listed. */
    public enum Severity {
        ERROR, WARNING;

        /** @return "error" or "warning", as compilers say it */
        public String word() {
            return this == ERROR ? "error" : "warning";
        }
    }

    /** kbh_check.pl's line: "File:Line: error|warning: message" (File absolute, or empty). */
    private static final Pattern LINE = Pattern.compile("^(.*?):(\\d+|\\?): (error|warning): (.*)$");

    /** @return the finding of one of kbh_check.pl's lines, or empty for a line that is none */
    static Optional<Finding> parse(String line) {
        Matcher m = LINE.matcher(line);
        if (!m.matches()) {
            return Optional.empty();
        }
        Path file = m.group(1).isEmpty() ? null : Path.of(m.group(1));
        int lineNo = m.group(2).equals("?") ? 0 : Integer.parseInt(m.group(2));
        Severity s = m.group(3).equals("error") ? Severity.ERROR : Severity.WARNING;
        return Optional.of(new Finding(file, lineNo, s, m.group(4)));
    }

    /**
     * @param folder the folder as the user named it, to name a finding without a file
     * @return "FILE:LINE: error: message", FILE relative to the working folder when it is inside it, else absolute
     */
    public String format(Path folder) {
        String where = file == null ? shown(folder) : shown(file) + (line > 0 ? ":" + line : "");
        return where + ": " + severity.word() + ": " + kbh.util.Printable.of(message);
    }

    /** @return the path relative to the working folder when inside it (as a compiler names files), else absolute */
    public static String shown(Path p) {
        Path abs = p.toAbsolutePath().normalize();
        Path here = Path.of("").toAbsolutePath();
        return abs.startsWith(here) && !abs.equals(here) ? here.relativize(abs).toString() : abs.toString();
    }
}
