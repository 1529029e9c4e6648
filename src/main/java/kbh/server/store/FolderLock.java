package kbh.server.store;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * One server per data folder: an OS lock on {@code kbh.lock}, held while the
 * server runs and let go by the OS when the process dies, even by SIGKILL, so
 * a restart after a crash is never refused. The file holds a random token of
 * the server that locked it: a deleted lock file cannot be told from a free
 * one by the OS, but {@link DatabaseLease} can tell by the token.
 */
public final class FolderLock implements AutoCloseable {
    private final FileChannel channel;
    private final FileLock lock;
    private final String token;
    private final String previous;

    private FolderLock(FileChannel channel, FileLock lock, String token, String previous) {
        this.channel = channel;
        this.lock = lock;
        this.token = token;
        this.previous = previous;
    }

    /** @return this server's token, written in the lock file */
    public String token() {
        return token;
    }

    /** @return the token the lock file held when this server locked it: the last holder's, "" for a new file */
    public String previousToken() {
        return previous;
    }

    /** @throws StoreException when another server holds the folder, naming it */
    public static FolderLock take(Path dataDir) {
        Path f = dataDir.resolve("kbh.lock");
        try {
            DataFolder.make(dataDir);
            DataFolder.makeOwnerOnly(f);
            FileChannel ch = FileChannel.open(f, StandardOpenOption.CREATE, StandardOpenOption.READ,
                    StandardOpenOption.WRITE);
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
            String previous = read(ch);
            String token = java.util.UUID.randomUUID().toString(); // an identity, not a secret
            ch.truncate(0);
            ch.write(ByteBuffer.wrap(token.getBytes(StandardCharsets.US_ASCII)), 0);
            return new FolderLock(ch, l, token, previous);
        } catch (IOException e) {
            throw new StoreException("cannot use the data folder " + dataDir + " (" + kbh.util.TextFiles.why(e) + "); give --data a folder"
                    + " this user may write");
        }
    }

    private static String read(FileChannel ch) throws IOException {
        ByteBuffer b = ByteBuffer.allocate(256);
        ch.read(b, 0);
        return new String(b.array(), 0, b.position(), StandardCharsets.US_ASCII).trim();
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
