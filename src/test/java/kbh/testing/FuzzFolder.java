package kbh.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;

/** A temporary folder for the files a property writes, one per class of properties (jqwik has no @TempDir). */
public final class FuzzFolder {
    private FuzzFolder() {
    }

    /** @return a new empty folder under the system's temporary folder */
    public static Path create(String name) {
        try {
            return Files.createTempDirectory(name);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Deletes the folder and all in it; links are removed, not followed. jqwik's shrinker may still be writing
     * when the container ends, so what cannot be deleted is left to the system's clean-up.
     */
    public static void delete(Path dir) {
        try (var all = Files.walk(dir)) {
            all.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // Left behind under /tmp: nothing a later run reads.
        }
    }
}
