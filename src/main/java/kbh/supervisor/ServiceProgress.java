package kbh.supervisor;

/**
 * How far a request's service has got, as it was when asked: a snapshot, not the live service the Service
 * Coordinator works through.
 *
 * @param requestId the request served
 * @param tasksDone how many of its tasks are done
 * @param tasks how many tasks it has
 */
public record ServiceProgress(long requestId, int tasksDone, int tasks) {
}
