package kbh.scenario;

/** A scenario file that cannot be read: the message names file, line and what is wrong. */
public final class ScenarioFileException extends RuntimeException {
    /** @param message "file:line: what is wrong" */
    public ScenarioFileException(String message) {
        super(message);
    }
}
