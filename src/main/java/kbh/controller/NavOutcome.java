package kbh.controller;

/** How a navigation leg of the Controller ended. */
public enum NavOutcome {
    /** At the goal; the robot localized itself there. */
    ARRIVED,
    /** Stalled repeatedly, waited too long for an obstacle, or ran out of time. */
    BLOCKED,
    /** No path exists on the map; the robot did not move. */
    UNREACHABLE,
    /** Cancelled by {@link Controller#abort()}. */
    ABORTED
}
