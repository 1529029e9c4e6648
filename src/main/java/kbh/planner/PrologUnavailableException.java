package kbh.planner;

/** SWI-Prolog or JPL is missing from this machine: an environment problem, exit code 3. */
public final class PrologUnavailableException extends RuntimeException {
    /** @param message what is missing and how to install it */
    public PrologUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
