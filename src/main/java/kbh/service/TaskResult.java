package kbh.service;

/**
 * What became of one task on arrival, as the execution-time policies of the
 * Policy-Base decided it (for a hand-over: could the receiver take it, and
 * if not, failure_action/3).
 *
 * @param ref the task
 * @param outcome what happened
 * @param event the timeline's kind and sentence, e.g. "delivered", "Delivered object 4 (Fax, confidential) to lee"
 * @param reason for a task that failed: why, as the request's record keeps it; else null
 * @param serviceFinished true when this task was the service's last (the request is completed)
 */
public record TaskResult(TaskRef ref, Outcome outcome, Event event, String reason, boolean serviceFinished) {
    /** The four answers of the thesis's execution-time policies. */
    public enum Outcome {
        /** The task was carried out. */
        DONE,
        /** The task failed and the request with it (give_up, or a place the robot cannot reach). */
        FAILED,
        /** The task failed; it is tried once more after the remaining visits (retry_after_remaining). */
        RETRY_LATER,
        /** The task failed; the rest is re-scheduled and the robot returns to its start (abort_and_return). */
        ABORT_ROUND
    }

    /** A line of the timeline: its kind and its sentence. */
    public record Event(kbh.util.EventKind kind, String text) {
    }

    /** @return a result not yet told whether the service is finished (the supervisor knows that) */
    public static TaskResult of(TaskRef ref, Outcome outcome, Event event, String reason) {
        return new TaskResult(ref, outcome, event, reason, false);
    }

    /** @return this result, saying whether the service is finished */
    public TaskResult finished(boolean done) {
        return new TaskResult(ref, outcome, event, reason, done);
    }
}
