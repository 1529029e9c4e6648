package kbh.service;

/**
 * How one change-location task ended.
 *
 * @param arrived true when the robot reached the place and localized
 * @param aborted true when the task was called off (a cancel or a shut-down), not failed
 * @param detail what happened, said to people (e.g. "arrived, 0.12 m from the place" or "blocked: ...")
 */
public record TaskOutcome(boolean arrived, boolean aborted, String detail) {
    /** @return an outcome that is neither arrived nor aborted: the task failed */
    public static TaskOutcome failed(String detail) {
        return new TaskOutcome(false, false, detail);
    }
}
