package kbh.world;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Reads the Player/Stage world-file syntax (the thesis's simulator input): {@code include},
 * {@code define NAME PARENT ( ... )} macros, {@code type ( key value ... )} entities with nested
 * entities, {@code [ ... ]} tuples, strings, numbers, {@code #} comments and {@code key[i]} keys.
 */
public final class WorldFileParser {
    /** A parsed file: top-level settings and expanded entities, in file order. */
    public record Parsed(Path file, Map<String, WorldValue> globals, List<WorldEntity> entities) {
    }

    private record Token(Kind kind, String text, double number, String where) {
    }

    private enum Kind { WORD, STRING, NUMBER, LBRACK, RBRACK, LPAREN, RPAREN, END }

    /** A block before macro expansion. */
    private record Raw(String type, Map<String, WorldValue> props, List<Raw> children, String where) {
    }

    private record Define(String parent, Raw body) {
    }

    private static final int MAX_MACRO_DEPTH = 64;

    private final Map<String, Define> defines = new LinkedHashMap<>();
    private final Map<String, WorldValue> globals = new LinkedHashMap<>();
    private final List<Raw> entities = new ArrayList<>();
    private final Set<Path> including = new HashSet<>();

    private WorldFileParser() {
    }

    /** @return the parsed and macro-expanded file */
    public static Parsed parse(Path file) {
        WorldFileParser p = new WorldFileParser();
        Path abs = file.toAbsolutePath().normalize();
        p.parseFile(abs, abs.getFileName() + ":1");
        List<WorldEntity> out = new ArrayList<>();
        for (Raw r : p.entities) {
            out.add(p.expand(r.type, r.props, r.children, r.where, 0));
        }
        return new Parsed(abs, p.globals, out);
    }

    private void parseFile(Path file, String includedFrom) {
        if (!Files.isRegularFile(file)) {
            throw new WorldFileException(includedFrom, "file not found: " + file);
        }
        if (!including.add(file)) {
            throw new WorldFileException(includedFrom, "include cycle through " + file);
        }
        String text;
        try {
            text = kbh.util.TextFiles.read(file);
        } catch (IOException e) {
            throw new WorldFileException(includedFrom, "cannot read " + file + ": " + kbh.util.TextFiles.why(e), e);
        }
        List<Token> tokens = tokenize(text, file.getFileName().toString());
        int[] pos = {0};
        while (tokens.get(pos[0]).kind != Kind.END) {
            Token t = tokens.get(pos[0]++);
            if (t.kind == Kind.RPAREN) {
                throw new WorldFileException(t.where, "unbalanced parenthesis: ')' without a matching '('");
            }
            if (t.kind != Kind.WORD) {
                throw new WorldFileException(t.where, "expected a keyword, found " + shown(t.text));
            }
            if (t.text.equals("include")) {
                Token name = expect(tokens, pos, Kind.STRING, "a quoted file name after include");
                parseFile(sibling(file, name.text, name.where), name.where);
            } else if (t.text.equals("define")) {
                Token name = expect(tokens, pos, Kind.WORD, "a macro name after define");
                Token parent = expect(tokens, pos, Kind.WORD, "a parent type after define " + name.text);
                expect(tokens, pos, Kind.LPAREN, "'(' after define " + name.text + " " + parent.text);
                Raw body = parseBody(tokens, pos, name.text, t.where);
                defines.put(name.text, new Define(parent.text, body));
            } else if (tokens.get(pos[0]).kind == Kind.LPAREN) {
                pos[0]++;
                entities.add(parseBody(tokens, pos, t.text, t.where));
            } else {
                globals.put(t.text, parseValue(tokens, pos, t));
            }
        }
        including.remove(file);
    }

    /** @return the file a world file names (an include, a bitmap), beside the world file */
    static Path sibling(Path file, String name, String where) {
        try {
            return file.resolveSibling(name).normalize();
        } catch (java.nio.file.InvalidPathException e) {
            throw new WorldFileException(where, shown(name) + " is not a file name ("
                    + e.getReason().toLowerCase(java.util.Locale.ROOT) + ")");
        }
    }

    /**
     * @return a word of the file as an error message quotes it: a setting name as it is, anything else only by
     *     its length, so that an include of some other file (a password list, say) does not echo it
     */
    static String shown(String word) {
        if (word.equals("end of file") || word.length() <= 1 || kbh.util.Printable.isSettingName(word)) {
            return "'" + kbh.util.Printable.of(word) + "'";
        }
        return "a word of " + word.length() + " characters that is no world-file word";
    }

    /** The deepest nesting of models in a world file: Stage worlds nest three or four. */
    static final int MAX_NESTING = 64;

    /** Parses up to and including the closing parenthesis. */
    private Raw parseBody(List<Token> tokens, int[] pos, String type, String where) {
        return parseBody(tokens, pos, type, where, 1);
    }

    private Raw parseBody(List<Token> tokens, int[] pos, String type, String where, int depth) {
        if (depth > MAX_NESTING) {
            throw new WorldFileException(where, "models nested more than " + MAX_NESTING + " deep");
        }
        Map<String, WorldValue> props = new LinkedHashMap<>();
        List<Raw> children = new ArrayList<>();
        while (true) {
            Token t = tokens.get(pos[0]++);
            if (t.kind == Kind.RPAREN) {
                return new Raw(type, props, children, where);
            }
            if (t.kind == Kind.END) {
                throw new WorldFileException(where, "unbalanced parenthesis: '" + type + " (' is never closed");
            }
            if (t.kind != Kind.WORD) {
                throw new WorldFileException(t.where, "expected a key or ')', found " + shown(t.text));
            }
            if (tokens.get(pos[0]).kind == Kind.LPAREN) {
                pos[0]++;
                children.add(parseBody(tokens, pos, t.text, t.where, depth + 1));
            } else {
                props.put(t.text, parseValue(tokens, pos, t));
            }
        }
    }

    private WorldValue parseValue(List<Token> tokens, int[] pos, Token key) {
        Token t = tokens.get(pos[0]++);
        switch (t.kind) {
            case NUMBER:
                return new WorldValue(List.of(t.number), false, t.where);
            case STRING:
            case WORD:
                return new WorldValue(List.of(t.text), false, t.where);
            case LBRACK: {
                List<Object> items = new ArrayList<>();
                while (true) {
                    Token e = tokens.get(pos[0]++);
                    if (e.kind == Kind.RBRACK) {
                        return new WorldValue(items, true, t.where);
                    }
                    if (e.kind == Kind.NUMBER) {
                        items.add(e.number);
                    } else if (e.kind == Kind.STRING || e.kind == Kind.WORD) {
                        items.add(e.text);
                    } else {
                        throw new WorldFileException(e.where, "bad tuple for " + shown(key.text) + ": unexpected "
                                + shown(e.text) + " (missing ']'?)");
                    }
                }
            }
            default:
                throw new WorldFileException(t.where, "missing value for " + shown(key.text) + ", found " + shown(t.text));
        }
    }

    private static Token expect(List<Token> tokens, int[] pos, Kind kind, String what) {
        Token t = tokens.get(pos[0]++);
        if (t.kind != kind) {
            throw new WorldFileException(t.where, "expected " + what + ", found " + shown(t.text));
        }
        return t;
    }

    private WorldEntity expand(String type, Map<String, WorldValue> props, List<Raw> children, String where, int depth) {
        if (depth > MAX_MACRO_DEPTH) {
            throw new WorldFileException(where, "macro '" + type + "' inherits from itself");
        }
        List<String> kinds = new ArrayList<>();
        kinds.add(type);
        Map<String, WorldValue> merged = new LinkedHashMap<>();
        List<WorldEntity> kids = new ArrayList<>();
        Define d = defines.get(type);
        if (d != null) {
            // The macro's own settings come first so the instance's settings override them.
            WorldEntity parent = expand(d.parent, d.body.props, d.body.children, d.body.where, depth + 1);
            kinds.addAll(parent.kinds());
            merged.putAll(parent.properties());
            kids.addAll(parent.children());
        }
        merged.putAll(props);
        for (Raw c : children) {
            kids.add(expand(c.type, c.props, c.children, c.where, depth + 1));
        }
        return new WorldEntity(kinds, merged, kids, where);
    }

    private static List<Token> tokenize(String s, String file) {
        List<Token> out = new ArrayList<>();
        int line = 1;
        int i = 0;
        int n = s.length();
        while (i < n) {
            char c = s.charAt(i);
            String where = file + ":" + line;
            if (c == '\n') {
                line++;
                i++;
            } else if (Character.isWhitespace(c)) {
                i++;
            } else if (c == '#') {
                while (i < n && s.charAt(i) != '\n') {
                    i++;
                }
            } else if (c == '"') {
                int j = i + 1;
                while (j < n && s.charAt(j) != '"' && s.charAt(j) != '\n') {
                    j++;
                }
                if (j >= n || s.charAt(j) != '"') {
                    throw new WorldFileException(where, "unterminated string");
                }
                out.add(new Token(Kind.STRING, s.substring(i + 1, j), 0, where));
                i = j + 1;
            } else if (c == '(' || c == ')') {
                out.add(new Token(c == '(' ? Kind.LPAREN : Kind.RPAREN, String.valueOf(c), 0, where));
                i++;
            } else if (c == '[' || c == ']') {
                out.add(new Token(c == '[' ? Kind.LBRACK : Kind.RBRACK, String.valueOf(c), 0, where));
                i++;
            } else {
                int j = i;
                while (j < n && !Character.isWhitespace(s.charAt(j)) && "()[]\"#".indexOf(s.charAt(j)) < 0) {
                    j++;
                }
                String word = s.substring(i, j);
                // key[i]: an index glued to a word names one element of an array setting (point[0]).
                if (j < n && s.charAt(j) == '[' && Character.isLetter(c)) {
                    int k = s.indexOf(']', j);
                    if (k > j + 1 && s.substring(j + 1, k).trim().matches("\\d+")) {
                        word = word + "[" + s.substring(j + 1, k).trim() + "]";
                        j = k + 1;
                    }
                }
                out.add(number(word, where).orElse(new Token(Kind.WORD, word, 0, where)));
                i = j;
            }
        }
        out.add(new Token(Kind.END, "end of file", 0, file + ":" + line));
        return out;
    }

    private static java.util.Optional<Token> number(String word, String where) {
        char c = word.charAt(0);
        if (!(Character.isDigit(c) || c == '-' || c == '+' || c == '.')) {
            return java.util.Optional.empty();
        }
        try {
            return java.util.Optional.of(new Token(Kind.NUMBER, word, Double.parseDouble(word), where));
        } catch (NumberFormatException e) {
            return java.util.Optional.empty();
        }
    }
}
