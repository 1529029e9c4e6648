package kbh.supervisor;

/** What a cancel did: the request left the plan, or why not. */
public enum CancelResult {
    /** The request was taken out wherever it stood (queued, in a round, or being served). */
    CANCELLED,
    /** No request has this id. */
    UNKNOWN,
    /** The request already ended (completed, failed, cancelled or refused). */
    NOT_OUTSTANDING,
    /** The Policy-Base's cancellation policy does not let this user withdraw it. */
    NOT_ALLOWED
}
