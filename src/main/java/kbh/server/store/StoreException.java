package kbh.server.store;

/** The data folder or its database cannot be used; the message names the file and why. */
public final class StoreException extends RuntimeException {
    public StoreException(String message) {
        super(message);
    }
}
