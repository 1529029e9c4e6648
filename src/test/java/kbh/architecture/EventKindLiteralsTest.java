package kbh.architecture;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import kbh.util.EventKind;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/**
 * The timeline's event kinds are one type, {@link EventKind}: no source writes a kind as a string where events are
 * made or read (a statement that adds to a timeline, makes an event, or reads an event's kind; JSON fields that
 * share a kind's name, such as an event's "request" id, are fields, not kinds).
 */
class EventKindLiteralsTest {
    private static final Pattern LITERAL = Pattern.compile("\"([a-z_]+)\"");
    private static final Pattern ABOUT_EVENTS = Pattern.compile("timeline(\\(\\))?\\.add\\(|\\.kind\\(\\)|Event\\(");

    @Test
    void noEventKindIsAStringLiteralOutsideTheEventType() throws IOException {
        List<String> words = Stream.of(EventKind.values()).map(EventKind::word).toList();
        List<String> found = new ArrayList<>();
        try (Stream<Path> files = Files.walk(KbhHome.get().resolve("src/main/java"))) {
            for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                if (f.getFileName().toString().equals("EventKind.java")) {
                    continue;
                }
                // Statements, not lines: an add(...) may run over several lines.
                for (String statement : Files.readString(f).split(";")) {
                    if (!ABOUT_EVENTS.matcher(statement).find() || statement.contains("@Json")) {
                        continue;
                    }
                    Matcher m = LITERAL.matcher(statement);
                    while (m.find()) {
                        // A JSON field of the same name ("request": the id) is read as path("request"); a
                        // scenario's verb of the same name is a case label.
                        boolean field = statement.startsWith("path(", m.start() - 5)
                                || statement.startsWith("get(", m.start() - 4)
                                || statement.startsWith("case ", m.start() - 5);
                        if (words.contains(m.group(1)) && !field) {
                            found.add(f.getFileName() + ": \"" + m.group(1) + "\"");
                        }
                    }
                }
            }
        }
        assertEquals(List.of(), found);
    }
}
