package kbh.docs;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The outputs a document shows under a marker {@code <!-- output: kbh ARGS -->}: the fenced block right
 * after it starts with the line {@code $ ./kbh ARGS} and holds what that command prints.
 */
record MarkedOutputs(String command, List<String> shown) {
    private static final Pattern MARKER = Pattern.compile("^<!-- output: (kbh .+?) -->$");

    /**
     * @param doc a Markdown file
     * @return every marked block, in the order of the file
     * @throws IllegalStateException when a marker has no fenced block after it, or the block's first line is not
     *     the command
     */
    static List<MarkedOutputs> in(Path doc) throws IOException {
        List<String> lines = Files.readAllLines(doc);
        List<MarkedOutputs> found = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            Matcher m = MARKER.matcher(lines.get(i).strip());
            if (!m.matches()) {
                continue;
            }
            String command = m.group(1);
            int at = i + 1;
            if (at + 1 >= lines.size() || !lines.get(at).startsWith("```")
                    || !lines.get(at + 1).equals("$ ./" + command)) {
                throw new IllegalStateException(doc + ":" + (i + 1) + ": the marker for '" + command
                        + "' must be followed by a fenced block whose first line is '$ ./" + command + "'");
            }
            List<String> shown = new ArrayList<>();
            int j = at + 2;
            while (j < lines.size() && !lines.get(j).startsWith("```")) {
                shown.add(lines.get(j++));
            }
            if (j == lines.size()) {
                throw new IllegalStateException(doc + ":" + (at + 1) + ": the block for '" + command + "' is not closed");
            }
            found.add(new MarkedOutputs(command, shown));
        }
        return found;
    }

    /** @return the command's arguments after {@code kbh} (split at spaces: the marked commands quote nothing) */
    String[] args() {
        return command.substring("kbh ".length()).split(" +");
    }

    /**
     * What may differ from one machine to the next: absolute paths (the project's folder, where libjpl.so is)
     * and version numbers (of SWI-Prolog, JPL, JBox2D).
     *
     * @param line a line of output
     * @return the line with each absolute path as {@code <path>} and each dotted version as {@code <version>}
     */
    static String normalised(String line) {
        String s = line.stripTrailing();
        s = s.replaceAll("(?<=^|[\\s(=])/[\\w.+-]+(?:/[\\w.+-]+)*/?", "<path>");
        s = s.replaceAll("\\b\\d+(?:\\.\\d+)+(?:-[A-Za-z]\\w*)?\\b", "<version>");
        return s;
    }
}
