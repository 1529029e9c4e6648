package kbh.testing;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;

/**
 * Hostile and clumsy inputs for the property tests: random text and bytes, and
 * valid files with a few mutations of the kinds that broke KBH's readers before
 * (issue 15): characters inserted, deleted and replaced, huge numbers, NaN,
 * Infinity and -0, deep nesting, long lists, a byte-order mark, control
 * characters, invalid UTF-8 and CRLF line ends.
 */
public final class Hostile {
    /** What a person's file may hold where a value belongs: the edge cases of every number reader. */
    private static final List<String> VALUES = List.of("NaN", "-NaN", "nan", "Infinity", "-Infinity", "+Infinity",
            "inf", "1e308", "1e309", "-1e308", "4.9e-324", "1e-400", "-0", "-0.0", "0", "-1", "1.5", ".5", "5.", "1e",
            "99999999999999999999", "9223372036854775807", "9223372036854775808", "-9223372036854775809", "0x1F",
            "0b101", "1_000", "0'a", "1.0Inf", "1.5NaN", "00:00:05", "-00:00:05", "99:99:99", "1e12", "yes", "no",
            "null", "true", "");

    /** Characters and fragments that open, close or escape something in one of the formats. */
    private static final List<String> SYNTAX = List.of("'", "\"", "''", "\"\"", "\\", "\\n", "\\u0000", "%", "#",
            "(", ")", "[", "]", "{", "}", ",", ".", ";", ":", ":-", ":- halt.", "|", "0'", "/*", "*/", " ", "\t",
            "\r", "\n", "\r\n", "\uFEFF", "\u0000", "\u001b[31m", "\u0007", "\u0085", "\u2028", "\u00e9", "\ud83e\udd16");

    /** Bytes that are not UTF-8: a lone continuation, a cut sequence, an overlong NUL, an encoded surrogate. */
    private static final List<byte[]> BAD_UTF8 = List.of(new byte[] {(byte) 0xFF}, new byte[] {(byte) 0x80},
            new byte[] {(byte) 0xC3}, new byte[] {(byte) 0xC0, (byte) 0x80}, new byte[] {(byte) 0xED, (byte) 0xA0,
                (byte) 0x80}, new byte[] {(byte) 0xF8, (byte) 0x88, (byte) 0x80, (byte) 0x80, (byte) 0x80});

    private Hostile() {
    }

    /** A generated input: its bytes, shown escaped and cut when jqwik reports it. */
    public record Input(byte[] bytes) {
        /** @return the bytes read as UTF-8, bad sequences replaced */
        public String text() {
            return new String(bytes, StandardCharsets.UTF_8);
        }

        @Override
        public String toString() {
            String t = text();
            StringBuilder b = new StringBuilder();
            t.codePoints().limit(600).forEach(c -> {
                if (c < 0x20 || c == 0x7f || c == 0xFFFD || c == 0xFEFF || (c >= 0x80 && c < 0xA0)) {
                    b.append(String.format("\\u%04x", c));
                } else {
                    b.appendCodePoint(c);
                }
            });
            return bytes.length + " bytes: " + b + (t.codePointCount(0, t.length()) > 600 ? "..." : "");
        }
    }

    /** One edit of a text: what, where (a fraction of its length) and with what. */
    private record Edit(int kind, double at, int length, String with) {
        String applyTo(String s) {
            int i = (int) Math.min(s.length(), Math.floor(at * (s.length() + 1)));
            int end = Math.min(s.length(), i + length);
            return switch (kind) {
                case 0 -> s.substring(0, i) + with + s.substring(i); // insert
                case 1 -> s.substring(0, i) + s.substring(end); // delete a stretch
                case 2 -> s.substring(0, i) + with + s.substring(end); // replace a stretch
                case 3 -> s.substring(0, i) + s.substring(i, end).repeat(2) + s.substring(i); // duplicate a stretch
                default -> s.substring(0, i); // cut the file short
            };
        }
    }

    /** @return text that nests or repeats something past what any of KBH's files needs */
    public static Arbitrary<String> deep() {
        Arbitrary<Integer> n = Arbitraries.of(3, 65, 200, 2_000, 20_000, 120_000);
        return Combinators.combine(n, Arbitraries.of("(", "[", "f(", "a(b,", "model ( ", "{"))
                .as((count, open) -> {
                    String close = open.equals("[") ? "]" : open.equals("{") ? "}" : ")";
                    return open.repeat(count) + "x" + close.repeat(count);
                });
    }

    /** @return long flat lists, as a facts file or a world tuple would write them */
    public static Arbitrary<String> longLists() {
        return Combinators.combine(Arbitraries.of(10_001, 70_000, 210_000), Arbitraries.of("1 ", "kim,", "1,"))
                .as((count, item) -> "[" + item.repeat(count) + "1]");
    }

    /**
     * @param valid a file that reads without error
     * @param words the format's own words (keywords, names of the bundled files), spliced in at random places
     * @return the valid file with one to eight edits, then maybe CRLF line ends, a BOM and bad UTF-8 bytes
     */
    public static Arbitrary<Input> mutationsOf(List<String> valid, List<String> words) {
        List<String> lines = new ArrayList<>();
        valid.forEach(v -> lines.addAll(v.lines().toList()));
        Arbitrary<String> with = Arbitraries.frequencyOf(
                net.jqwik.api.Tuple.of(6, Arbitraries.of(VALUES)),
                net.jqwik.api.Tuple.of(6, Arbitraries.of(SYNTAX)),
                net.jqwik.api.Tuple.of(4, Arbitraries.of(words.isEmpty() ? List.of("x") : words)),
                net.jqwik.api.Tuple.of(3, Arbitraries.of(lines).map(l -> l + "\n")),
                net.jqwik.api.Tuple.of(3, Arbitraries.strings().ofMaxLength(6)),
                net.jqwik.api.Tuple.of(1, deep()),
                net.jqwik.api.Tuple.of(1, longLists()));
        Arbitrary<Edit> edit = Combinators.combine(Arbitraries.integers().between(0, 4).withDistribution(
                net.jqwik.api.RandomDistribution.uniform()), Arbitraries.doubles().between(0, 1),
                Arbitraries.integers().between(1, 40), with).as(Edit::new)
                .filter(e -> e.kind != 4 || e.at > 0.3); // cutting is one edit among five, rarer near the top
        return Combinators.combine(Arbitraries.of(valid), edit.list().ofMinSize(1).ofMaxSize(8), encodings())
                .as((file, edits, encoding) -> {
                    String s = file;
                    for (Edit e : edits) {
                        s = e.applyTo(s);
                    }
                    return new Input(encoding.encode(s));
                });
    }

    /** @return any text at all, of any characters, and any bytes */
    public static Arbitrary<Input> randomText() {
        Arbitrary<Input> chars = Arbitraries.strings().all().ofMaxLength(300)
                .map(s -> new Input(s.getBytes(StandardCharsets.UTF_8)));
        Arbitrary<Input> printable = Arbitraries.strings().withCharRange(' ', '~').withChars("\n\t\r").ofMaxLength(300)
                .map(s -> new Input(s.getBytes(StandardCharsets.UTF_8)));
        Arbitrary<Input> bytes = Arbitraries.bytes().array(byte[].class).ofMaxSize(300).map(Input::new);
        return Arbitraries.oneOf(chars, printable, bytes);
    }

    /** How the edited text is written: UTF-8, maybe with CRLF, a BOM, or a bad byte sequence somewhere. */
    private record Encoding(boolean crlf, boolean bom, byte[] bad, double at) {
        byte[] encode(String s) {
            String t = crlf ? s.replace("\r\n", "\n").replace("\n", "\r\n") : s;
            byte[] utf8 = ((bom ? "\uFEFF" : "") + t).getBytes(StandardCharsets.UTF_8);
            if (bad == null) {
                return utf8;
            }
            int i = (int) Math.min(utf8.length, Math.floor(at * (utf8.length + 1)));
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            out.write(utf8, 0, i);
            out.writeBytes(bad);
            out.write(utf8, i, utf8.length - i);
            return out.toByteArray();
        }
    }

    private static Arbitrary<Encoding> encodings() {
        Arbitrary<byte[]> bad = Arbitraries.frequencyOf(net.jqwik.api.Tuple.of(8, Arbitraries.<byte[]>just(null)),
                net.jqwik.api.Tuple.of(1, Arbitraries.of(BAD_UTF8)));
        return Combinators.combine(Arbitraries.of(false, false, false, true), Arbitraries.of(false, false, false, true),
                bad, Arbitraries.doubles().between(0, 1)).as(Encoding::new);
    }
}
