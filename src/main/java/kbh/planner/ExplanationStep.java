package kbh.planner;

import java.util.List;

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

    /**
     * @return the sentences about one request: the steps that name it, when the Policy-Base names the request of
     *     each step (explanation/1); from a Policy-Base that gives lines only, the lines that speak of
     *     "request N" (at the start, or as words of their own)
     */
    public static List<String> about(long requestId, List<ExplanationStep> steps) {
        if (steps.stream().anyMatch(s -> s.requestId() != 0)) {
            return steps.stream().filter(s -> s.requestId() == requestId).map(ExplanationStep::text).toList();
        }
        String name = "request " + requestId;
        return steps.stream().map(ExplanationStep::text).filter(l -> l.startsWith(name + " ")
                || l.contains(" " + name + " ") || l.endsWith(" " + name)).toList();
    }
}
