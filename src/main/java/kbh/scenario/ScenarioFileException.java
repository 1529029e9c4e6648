package kbh.scenario;

/** A scenario file that cannot be read: the message names file, line and what is wrong. */
public final class ScenarioFileException extends RuntimeException {
    /**
     * @param message "file:line: what is wrong"; the words it quotes from the file are shown with their control
     *     characters and line separators escaped, so that it stays one line
     */
    public ScenarioFileException(String message) {
        super(kbh.util.Printable.inLine(message));
    }
}
