package kbh.hri.remote;

/** The server refused a call, or could not be reached: its one sentence, and the HTTP status (0: no answer). */
public final class RemoteException extends RuntimeException {
    private final int status;

    public RemoteException(int status, String message) {
        super(message);
        this.status = status;
    }

    /** @return the HTTP status, or 0 when the server did not answer */
    public int status() {
        return status;
    }
}
