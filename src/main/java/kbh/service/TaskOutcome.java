package kbh.service;

/**
 * How one change-location task ended.
 *
 * @param arrived true when the robot reached the place and localized
 * @param detail what happened, said to people (e.g. "arrived, 0.12 m from the place" or "blocked: ...")
 */
public record TaskOutcome(boolean arrived, String detail) {
}
