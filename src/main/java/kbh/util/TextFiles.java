package kbh.util;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.MalformedInputException;
import java.nio.charset.StandardCharsets;
import java.nio.charset.UnmappableCharacterException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;

/**
 * Reading the text files people write (worlds, scenarios, CSV facts) the same
 * way everywhere: UTF-8, a byte-order mark from a Windows editor or a
 * spreadsheet dropped, and I/O failures said in words.
 */
public final class TextFiles {
    private TextFiles() {
    }

    /** @return the file's text, without a leading byte-order mark */
    public static String read(Path file) throws IOException {
        String text = Files.readString(file, StandardCharsets.UTF_8);
        return text.startsWith("\uFEFF") ? text.substring(1) : text;
    }

    /** @return the file's lines, without a leading byte-order mark */
    public static List<String> lines(Path file) throws IOException {
        return read(file).lines().toList();
    }

    /**
     * Reads a file that must be text, saying where it is not: a binary file or another
     * encoding gets the line of its first byte that is not UTF-8, or of its first control
     * character (other than tab, line breaks and form feed).
     *
     * @return the file's text, without a leading byte-order mark
     * @throws NotText naming the line; other IOExceptions as {@link #read}
     */
    public static String readText(Path file) throws IOException {
        byte[] bytes = Files.readAllBytes(file);
        CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length); // UTF-8 never gives more chars than bytes
        CoderResult result = decoder.decode(in, out, true);
        if (result.isError()) {
            throw new NotText(1 + count(bytes, in.position()), "not UTF-8 text (a binary file, or another encoding?)");
        }
        decoder.flush(out);
        String text = out.flip().toString();
        int line = 1;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '\n') {
                line++;
            } else if ((c < 0x20 && c != '\t' && c != '\r' && c != '\f') || c == 0x7F) {
                throw new NotText(line, String.format(java.util.Locale.ROOT, "not text: it holds the control character U+%04X (a binary file?)",
                        (int) c));
            }
        }
        return text.startsWith("\uFEFF") ? text.substring(1) : text;
    }

    private static int count(byte[] bytes, int end) {
        int n = 0;
        for (int i = 0; i < end; i++) {
            n += bytes[i] == '\n' ? 1 : 0;
        }
        return n;
    }

    /** A file that is not text; the message says why, {@link #line()} where it shows first. */
    public static final class NotText extends IOException {
        private final int line;

        NotText(int line, String why) {
            super(why);
            this.line = line;
        }

        /** @return the line (from 1) of the first byte or character that is not text */
        public int line() {
            return line;
        }
    }

    /** @return why a file could not be read or written, in words (java.nio's messages are often just the path) */
    public static String why(IOException e) {
        if (e instanceof NotText) {
            return e.getMessage();
        }
        if (e instanceof MalformedInputException || e instanceof UnmappableCharacterException) {
            return "it is not UTF-8 text (a binary file, or another encoding?)";
        }
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof NoSuchFileException n) {
            return n.getReason() != null ? n.getReason() : "no such file or folder";
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return String.valueOf(e.getMessage());
    }
}
