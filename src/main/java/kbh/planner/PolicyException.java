package kbh.planner;

/** A policy raised a Prolog error while planning (a bug in the knowledge base, not in the request). */
public final class PolicyException extends RuntimeException {
    /** @param message names the query and the Prolog error */
    public PolicyException(String message) {
        super(message);
    }
}
