package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneOffset;
import org.junit.jupiter.api.Test;

/** Issue 27's rows about the data folder on disk: who may read it, an emptied database, a second server. */
class StoreHardeningTest {
    private static String mode(Path p) throws Exception {
        return PosixFilePermissions.toString(Files.getPosixFilePermissions(p));
    }

    @Test
    void aNewDataFolderAndItsDatabaseFilesAreTheOwnersOnly() throws Exception {
        Path data = Files.createTempDirectory("kbh-perm").resolve("data");
        try (FolderLock lock = FolderLock.take(data); Store store = Store.open(data)) {
            store.audit("n01", "login", "allowed", null, "a write, so that the -wal and -shm exist");
            assertEquals("rwx------", mode(data));
            for (String f : new String[] {"kbh.sqlite", "kbh.sqlite-wal", "kbh.sqlite-shm", "kbh.lock"}) {
                assertTrue(Files.exists(data.resolve(f)), f);
                assertEquals("rw-------", mode(data.resolve(f)), f);
            }
        }
    }

    @Test
    void theDatabaseFilesOfAnOlderFolderAreNarrowedAtOpen() throws Exception {
        Path data = Files.createTempDirectory("kbh-perm-old");
        Store.open(data).close();
        Files.setPosixFilePermissions(data.resolve("kbh.sqlite"), PosixFilePermissions.fromString("rw-r--r--"));
        Store.open(data).close();
        assertEquals("rw-------", mode(data.resolve("kbh.sqlite")));
    }

    @Test
    void aCleanCloseLeavesTheWholeDatabaseInOneFile() throws Exception {
        Path data = Files.createTempDirectory("kbh-clean-close");
        try (Store store = Store.open(data)) {
            store.audit("n01", "login", "allowed", null, "a write that goes to the -wal first");
            assertTrue(Files.exists(data.resolve("kbh.sqlite-wal")));
        }
        assertTrue(Files.notExists(data.resolve("kbh.sqlite-wal")), "docs/server.md: a clean stop leaves one file");
    }

    @Test
    void anEmptyDatabaseFileIsRefusedNotTakenForANewFolder() throws Exception {
        Path data = Files.createTempDirectory("kbh-empty");
        Files.createFile(data.resolve("kbh.sqlite"));
        StoreException e = assertThrows(StoreException.class, () -> Store.open(data));
        assertTrue(e.getMessage().contains("is empty (0 bytes), so it was cut or replaced"), e.getMessage());
        assertEquals(0, Files.size(data.resolve("kbh.sqlite")), "nothing was made of it");
    }

    @Test
    void aSecondServerIsRefusedByTheDatabaseWhenTheLockFileWasDeleted() throws Exception {
        Path data = Files.createTempDirectory("kbh-two");
        try (FolderLock first = FolderLock.take(data); Store a = Store.open(data);
                DatabaseLease held = DatabaseLease.claim(a, first, Clock.systemUTC(), false)) {
            Files.delete(data.resolve("kbh.lock"));
            try (FolderLock second = FolderLock.take(data); Store b = Store.open(data)) { // the OS lock is fooled
                StoreException e = assertThrows(StoreException.class,
                        () -> DatabaseLease.claim(b, second, Clock.systemUTC(), false));
                assertTrue(e.getMessage().startsWith("another kbh serve (process " + ProcessHandle.current().pid()
                        + ") serves the database"), e.getMessage());
            }
        }
    }

    @Test
    void aRestartAfterACrashTakesTheLeaseAtOnce() throws Exception {
        Path data = Files.createTempDirectory("kbh-crash");
        FolderLock first = FolderLock.take(data);
        try (Store a = Store.open(data)) {
            DatabaseLease.claim(a, first, Clock.systemUTC(), false); // never closed: the process "died"
        }
        first.close(); // the OS lets go of a dead process's lock
        try (FolderLock again = FolderLock.take(data); Store b = Store.open(data);
                DatabaseLease lease = DatabaseLease.claim(b, again, Clock.systemUTC(), false)) {
            assertTrue(b.setting(DatabaseLease.KEY).startsWith(again.token() + " "));
        }
    }

    @Test
    void aLeaseNotRenewedForLongBelongsToAServerThatIsGone() throws Exception {
        Path data = Files.createTempDirectory("kbh-stale");
        Clock then = Clock.fixed(Instant.parse("2026-01-01T10:00:00Z"), ZoneOffset.UTC);
        try (FolderLock first = FolderLock.take(data); Store a = Store.open(data)) {
            DatabaseLease.claim(a, first, then, false);
            Files.delete(data.resolve("kbh.lock"));
            try (FolderLock second = FolderLock.take(data)) {
                Clock later = Clock.offset(then, DatabaseLease.STALE.plus(Duration.ofSeconds(1)));
                DatabaseLease.claim(a, second, later, false).close();
            }
        }
    }
}
