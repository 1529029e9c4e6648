package kbh.service;

/**
 * How one change-location task ended.
 *
 * @param arrived true when the robot reached the place and localized
 * @param aborted true when the task was called off (a cancel or a shut-down), not failed
 * @param detail what happened, said to people (e.g. "arrived, 0.12 m from the place" or "blocked: ...")
 * @param unconfirmed the requests whose hand-over there nobody confirmed in the time the Policy-Base gives
 */
public record TaskOutcome(boolean arrived, boolean aborted, String detail, java.util.Set<Long> unconfirmed) {
    public TaskOutcome {
        unconfirmed = java.util.Set.copyOf(unconfirmed);
    }

    /** An outcome with every hand-over confirmed (or none asked for). */
    public TaskOutcome(boolean arrived, boolean aborted, String detail) {
        this(arrived, aborted, detail, java.util.Set.of());
    }

    /** @return this outcome, with these requests' hand-overs not confirmed in time */
    public TaskOutcome withUnconfirmed(java.util.Set<Long> ids) {
        return new TaskOutcome(arrived, aborted, detail, ids);
    }

    /** @return true when the robot got there but nobody confirmed this request's hand-over in time */
    public boolean unconfirmed(long requestId) {
        return unconfirmed.contains(requestId);
    }

    /** @return an outcome that is neither arrived nor aborted: the task failed */
    public static TaskOutcome failed(String detail) {
        return new TaskOutcome(false, false, detail);
    }
}
