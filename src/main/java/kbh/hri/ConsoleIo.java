package kbh.hri;

/**
 * The HRI Panel's screen and keyboard: a terminal with line editing, or plain
 * lines from a pipe. Events from the robot's threads go through {@link #event}
 * so that they never break the line being typed.
 */
public interface ConsoleIo extends AutoCloseable {
    /** @return the next line typed, or null at the end of input */
    String readLine();

    /** @return a secret typed after the prompt, never echoed, or null at the end of input */
    String readSecret(String prompt);

    /** Prints the answer to a command (console thread). */
    void println(String line);

    /** Prints an event from any thread, above the line being typed. */
    void event(String line);

    /** Shows the progress line; plain mode ignores it (say {@code status} there). */
    void status(String line);

    /** @return true on a real terminal (line editing, status line) */
    boolean interactive();

    /** Gives the completer the words it may offer (people, places, services...). */
    default void setCompletion(CompletionWords words) {
    }

    @Override
    void close();
}
