package kbh.service;

/**
 * One task of one service inside a visit of the executive plan.
 *
 * @param requestId the request the service carries out
 * @param task the index of the task in the service's procedure
 * @param attempt 1 for the first try, 2 for a retry the failure policy asked for
 */
public record TaskRef(long requestId, int task, int attempt) {
}
