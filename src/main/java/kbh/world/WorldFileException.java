package kbh.world;

/** A world file that cannot be loaded (Player/Stage world-file syntax); the message names file:line. */
public class WorldFileException extends RuntimeException {
    public WorldFileException(String where, String message) {
        super(where + ": " + message);
    }

    public WorldFileException(String where, String message, Throwable cause) {
        super(where + ": " + message, cause);
    }
}
