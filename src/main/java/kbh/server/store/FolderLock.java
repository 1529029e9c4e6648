package kbh.server.store;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * One server per data folder: an OS lock on {@code kbh.lock}, held while the
 * server runs and let go by the OS when the process dies, even by SIGKILL, so
 * a restart after a crash is never refused.
 */
public final class FolderLock implements AutoCloseable {
    private final FileChannel channel;
    private final FileLock lock;

    private FolderLock(FileChannel channel, FileLock lock) {
        this.channel = channel;
        this.lock = lock;
    }

    /** @throws StoreException when another server holds the folder, naming it */
    public static FolderLock take(Path dataDir) {
        Path f = dataDir.resolve("kbh.lock");
        try {
            Files.createDirectories(dataDir);
            FileChannel ch = FileChannel.open(f, StandardOpenOption.CREATE, StandardOpenOption.WRITE);
            FileLock l;
            try {
                l = ch.tryLock();
            } catch (OverlappingFileLockException e) {
                l = null;
            }
            if (l == null) {
                ch.close();
                throw new StoreException("the data folder " + dataDir + " is in use by another kbh serve (it holds "
                        + f + "); stop that server, or give this one another --data DIR");
            }
            return new FolderLock(ch, l);
        } catch (IOException e) {
            throw new StoreException("cannot use the data folder " + dataDir + " (" + kbh.util.TextFiles.why(e) + "); give --data a folder"
                    + " this user may write");
        }
    }

    @Override
    public void close() {
        try {
            lock.release();
            channel.close();
        } catch (IOException e) {
            // the OS lets go of the lock with the process anyway
        }
    }
}
