package kbh.planner;

/**
 * One step of the Policy-Base's explanation of a plan: why a request is where the plan puts it (explain_plan's
 * explanation/1: step(RequestId, Text)), or a line about no one request.
 *
 * @param requestId the request the step explains, or 0 when it is about no one request (a round, a room, a
 *     Policy-Base whose explain_plan gives lines only)
 * @param text the sentence, as the Policy-Base says it
 */
public record ExplanationStep(long requestId, String text) {
    /** @return a step about no one request */
    public static ExplanationStep line(String text) {
        return new ExplanationStep(0, text);
    }
}
