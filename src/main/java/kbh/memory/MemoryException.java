package kbh.memory;

/** The Long-Term Memory cannot be opened, read or written; the message names the file and what is wrong. */
public final class MemoryException extends RuntimeException {
    public MemoryException(String message) {
        super(message);
    }
}
