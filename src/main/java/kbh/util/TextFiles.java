package kbh.util;

import java.io.IOException;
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

    /** @return why a file could not be read or written, in words (java.nio's messages are often just the path) */
    public static String why(IOException e) {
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
