package kbh.server.store;

/**
 * The data folder or its database cannot be used. The message names the file and why, for the operator and the
 * log; {@link #sentence()} says it to a person over the API without the path or the database's own words.
 */
public final class StoreException extends RuntimeException {
    private final String sentence;

    public StoreException(String message) {
        this(message, message);
    }

    /** @param sentence what a client is told: no path, no SQLite code */
    public StoreException(String message, String sentence) {
        super(message);
        this.sentence = sentence;
    }

    /** @return the failure in words a person reads, without the database's path or codes */
    public String sentence() {
        return sentence;
    }
}
