package kbh.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import kbh.memory.MemoryManager;
import picocli.CommandLine.Option;

/** The Memory Manager's options of a headless run: which memory file to learn from and write to, and retention. */
public final class MemoryOptions {
    @Option(names = "--memory", paramLabel = "FILE",
            description = "Learn from and remember in this memory file (SQLite; made when new). Without it the run"
                    + " starts from an empty memory.")
    Path file;

    @Option(names = "--retention-days", paramLabel = "DAYS", defaultValue = "" + MemoryManager.DEFAULT_RETENTION_DAYS,
            description = "Erase remembered experiences older than this on start (default: ${DEFAULT-VALUE}).")
    int retentionDays;

    /**
     * @return the memory file's Memory Manager, or an empty one in memory
     * @throws IllegalArgumentException naming the option when it is wrong
     */
    MemoryManager open() {
        checkRetention(retentionDays);
        if (file == null) {
            return MemoryManager.empty();
        }
        if (Files.isDirectory(file)) {
            throw new IllegalArgumentException("--memory " + file + " is a folder: give a file (a kbh serve data folder"
                    + " keeps its memory in " + kbh.server.store.Store.FILE + ")");
        }
        return MemoryManager.open(file, retentionDays, LocalDate::now);
    }

    static void checkRetention(int days) {
        if (days < 1) {
            throw new IllegalArgumentException("--retention-days must be at least 1, not " + days);
        }
    }
}
