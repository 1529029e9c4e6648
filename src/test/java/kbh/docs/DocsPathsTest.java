package kbh.docs;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/**
 * Every file the README and {@code docs/*.md} name is in the project: each relative link (and its
 * {@code #anchor}), each path in inline code, and each path argument of a command line in a fenced block.
 * Paths under {@code target/} (build output), placeholders and paths starting {@code ../} (outside the
 * project, said so in the text) are not looked for.
 */
class DocsPathsTest {
    private static final Path HOME = KbhHome.get().toAbsolutePath().normalize();
    private static final Pattern LINK = Pattern.compile("\\]\\(([^)\\s]+)\\)");
    private static final Pattern CODE = Pattern.compile("`([^`]+)`");
    private static final Pattern PATHLIKE = Pattern.compile("\\.?[\\w.-]+(?:/[\\w.-]+)+/?");
    /** Where a short path in the text is meant: the Policy-Base folders, the Java packages, the resources. */
    private static final List<String> BASES = List.of("", "src/main/prolog/", "src/main/java/", "src/main/java/kbh/",
            "src/main/java/kbh/server/", "src/test/java/", "src/test/java/kbh/", "src/main/resources/");
    private static final List<String> ENDINGS = List.of("", ".java");
    /** Words with a slash that the text uses as words, not paths. */
    private static final Set<String> WORDS = Set.of("yes/no", "JPL/swipl");

    static List<Path> documents() throws IOException {
        List<Path> docs = new ArrayList<>(List.of(HOME.resolve("README.md")));
        try (Stream<Path> s = Files.list(HOME.resolve("docs"))) {
            s.filter(p -> p.toString().endsWith(".md")).sorted().forEach(docs::add);
        }
        return docs;
    }

    @Test
    void everyLinkAndAnchorResolves() throws IOException {
        List<String> missing = new ArrayList<>();
        for (Path doc : documents()) {
            List<String> lines = Files.readAllLines(doc);
            for (int i = 0; i < lines.size(); i++) {
                Matcher m = LINK.matcher(lines.get(i));
                while (m.find()) {
                    String target = m.group(1);
                    if (target.matches("^[a-z]+:.*")) {
                        continue; // http:, https:, mailto:
                    }
                    String file = target.contains("#") ? target.substring(0, target.indexOf('#')) : target;
                    String anchor = target.contains("#") ? target.substring(target.indexOf('#') + 1) : null;
                    Path to = file.isEmpty() ? doc : doc.getParent().resolve(file).normalize();
                    if (!Files.exists(to)) {
                        missing.add(where(doc, i) + ": no file " + file);
                    } else if (anchor != null && !anchors(to).contains(anchor)) {
                        missing.add(where(doc, i) + ": no heading #" + anchor + " in " + HOME.relativize(to));
                    }
                }
            }
        }
        assertEquals(List.of(), missing);
    }

    @Test
    void everyPathNamedIsInTheProject() throws IOException {
        List<String> missing = new ArrayList<>();
        for (Path doc : documents()) {
            List<String> lines = Files.readAllLines(doc);
            boolean fenced = false;
            for (int i = 0; i < lines.size(); i++) {
                String line = lines.get(i);
                if (line.startsWith("```")) {
                    fenced = !fenced;
                    continue;
                }
                List<String> tokens = new ArrayList<>();
                if (fenced) {
                    String cmd = line.startsWith("$ ") ? line.substring(2) : line;
                    if (cmd.matches("^(\\./kbh|java|swipl|mvn|javac|bench/|docs/)\\S*\\s.*")) {
                        String beforeComment = cmd.replaceAll("\\s#\\s.*$", "");
                        tokens.addAll(List.of(beforeComment.split("\\s+")));
                    }
                } else {
                    Matcher m = CODE.matcher(line);
                    while (m.find()) {
                        tokens.addAll(List.of(m.group(1).split("\\s+")));
                    }
                }
                for (String token : tokens) {
                    String t = token.replaceAll("^[(\"']+|[)\"',;.:]+$", "").replaceFirst("^--[\\w-]+=", "");
                    if (isProjectPath(t) && !exists(doc, t)) {
                        missing.add(where(doc, i) + ": " + t);
                    }
                }
            }
        }
        assertEquals(List.of(), missing);
    }

    /** The README names the test command that CI runs, so the two cannot part. */
    @Test
    void ciRunsTheReadmesTestCommand() throws IOException {
        List<String> ci = Files.readAllLines(HOME.resolve(".ci/run")).stream()
                .filter(l -> !l.isBlank() && !l.startsWith("#") && !l.startsWith("set ") && !l.startsWith("cd "))
                .toList();
        assertEquals(List.of("./kbh test"), ci);
        assertTrue(Files.readString(HOME.resolve("README.md")).contains("`./kbh test`"));
    }

    private static boolean isProjectPath(String t) {
        return PATHLIKE.matcher(t).matches() && !t.startsWith("../") && !t.startsWith("target/")
                && !t.matches("[\\w.-]+/\\d+") // a predicate indicator, person/6
                && !t.matches(".*\\d/\\d.*") // a ratio, 1/90.2
                && !t.contains("...")
                && !t.matches("[A-Z_]+/.*") // a placeholder, DIR/api.csv
                && !WORDS.contains(t);
    }

    private static boolean exists(Path doc, String t) {
        if (Files.exists(doc.getParent().resolve(t))) {
            return true;
        }
        for (String base : BASES) {
            for (String ending : ENDINGS) {
                if (Files.exists(HOME.resolve(base + t + ending))) {
                    return true;
                }
            }
        }
        return false;
    }

    private static String where(Path doc, int i) {
        return HOME.relativize(doc) + ":" + (i + 1);
    }

    /** @return the anchors GitHub makes of a Markdown file's headings */
    static Set<String> anchors(Path doc) throws IOException {
        Set<String> out = new LinkedHashSet<>();
        boolean fenced = false;
        for (String line : Files.readAllLines(doc)) {
            if (line.startsWith("```")) {
                fenced = !fenced;
            } else if (!fenced && line.matches("^#{1,6} .*")) {
                out.add(slug(line.replaceFirst("^#+ ", "")));
            }
        }
        return out;
    }

    /** GitHub's rule: lower case, drop what is not a letter, digit, space, '-' or '_', a space becomes '-'. */
    static String slug(String heading) {
        return heading.strip().toLowerCase(Locale.ROOT).replaceAll("[^\\p{L}\\p{N} _-]", "").replace(' ', '-');
    }
}
