package kbh.planner;

/** A facts file given by a user (objects, persons, rooms, requests, users) that cannot be read. */
public final class FactsFileException extends RuntimeException {
    /**
     * @param message "file:line: what is wrong"; a value it quotes ('a\nb' in a facts file) is shown with its
     *     control characters and line breaks escaped, so that it stays one line
     */
    public FactsFileException(String message) {
        super(kbh.util.Printable.inLine(message));
    }
}
