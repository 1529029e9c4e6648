package kbh.supervisor;

/** What a confirmation of a hand-over ({@code received ID}) did. */
public enum HandOverResult {
    /** The robot waited at this request's hand-over; it drives on. */
    CONFIRMED,
    /** The robot is not waiting at a hand-over of this request now (not there yet, gone, or never). */
    NOT_AWAITED
}
