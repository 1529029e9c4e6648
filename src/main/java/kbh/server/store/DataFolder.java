package kbh.server.store;

import java.io.IOException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

/**
 * The data folder on disk: only its owner may read it. It holds bcrypt hashes, the audit log and patients' names
 * and rooms, so a new folder is made 700 and the database's files 600, whatever the umask says. SQLite gives its
 * -wal and -shm files the mode of the database file, so making {@code kbh.sqlite} 600 before SQLite first opens
 * it covers them too; files already there are narrowed at each open.
 */
final class DataFolder {
    private static final Set<PosixFilePermission> OWNER_DIR = PosixFilePermissions.fromString("rwx------");
    private static final Set<PosixFilePermission> OWNER_FILE = PosixFilePermissions.fromString("rw-------");
    /** The database file and the two SQLite keeps beside it in WAL mode. */
    private static final String[] SQLITE_SUFFIXES = {"", "-wal", "-shm"};

    private DataFolder() {
    }

    /** Makes the folder (700) when it does not exist; an existing folder is left as its owner set it. */
    static void make(Path dir) throws IOException {
        if (Files.isDirectory(dir)) {
            return;
        }
        if (!posix(dir.toAbsolutePath().getParent())) {
            Files.createDirectories(dir);
            return;
        }
        Files.createDirectories(dir, PosixFilePermissions.asFileAttribute(OWNER_DIR));
        Files.setPosixFilePermissions(dir, OWNER_DIR); // createDirectories' mode passes through the umask
    }

    /** Makes the file empty and 600 when it does not exist (a new database or lock file). */
    static void makeOwnerOnly(Path file) throws IOException {
        if (!posix(file.getParent())) {
            return;
        }
        try {
            Files.createFile(file, PosixFilePermissions.asFileAttribute(OWNER_FILE));
        } catch (FileAlreadyExistsException e) {
            // there already: narrowed below
        }
        narrow(file);
    }

    /** Narrows the database file and its -wal and -shm (those that exist) to 600. */
    static void narrowDatabase(Path db) throws IOException {
        for (String suffix : SQLITE_SUFFIXES) {
            Path f = db.resolveSibling(db.getFileName() + suffix);
            if (Files.exists(f) && posix(f.getParent())) {
                narrow(f);
            }
        }
    }

    private static void narrow(Path f) throws IOException {
        if (!Files.getPosixFilePermissions(f).equals(OWNER_FILE)) {
            Files.setPosixFilePermissions(f, OWNER_FILE);
        }
    }

    private static boolean posix(Path dir) throws IOException {
        Path existing = dir;
        while (existing != null && !Files.exists(existing)) {
            existing = existing.getParent();
        }
        return existing != null && Files.getFileStore(existing).supportsFileAttributeView("posix");
    }
}
