package kbh.planner;

/** A planning query ran past the KB Planner's time limit; the last good plan stays in force. */
public final class PlannerTimeoutException extends RuntimeException {
    /** @param message names the query and the limit */
    public PlannerTimeoutException(String message) {
        super(message);
    }
}
