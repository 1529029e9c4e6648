package kbh.planner;

/** A facts file given by a user (objects, persons, rooms, requests, users) that cannot be read. */
public final class FactsFileException extends RuntimeException {
    /** @param message "file:line: what is wrong" */
    public FactsFileException(String message) {
        super(message);
    }
}
