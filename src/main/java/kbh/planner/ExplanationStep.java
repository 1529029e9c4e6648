package kbh.planner;

import java.util.List;

/**
 * One step of the Policy-Base's explanation of a plan (the setting contract's explanation/2: step(Ids, Text)):
 * why the requests it names are where the plan puts them, or a line about no one request.
 *
 * @param requestIds the requests the step is about; none for a line about no one request (a round, a
 *     Policy-Base whose explain_plan gives lines only)
 * @param text the sentence, as the Policy-Base says it
 */
public record ExplanationStep(List<Long> requestIds, String text) {
    public ExplanationStep {
        requestIds = List.copyOf(requestIds);
    }

    /** @return a step about one request */
    public static ExplanationStep of(long requestId, String text) {
        return new ExplanationStep(List.of(requestId), text);
    }

    /** @return a step about no one request */
    public static ExplanationStep line(String text) {
        return new ExplanationStep(List.of(), text);
    }

    /**
     * @return the sentences about one request: the steps that name it, when the Policy-Base names the requests of
     *     its steps; from a Policy-Base that gives lines only, the lines that speak of "request N" (at the start,
     *     or as words of their own)
     */
    public static List<String> about(long requestId, List<ExplanationStep> steps) {
        return index(steps).apply(requestId);
    }

    /**
     * @return the sentences about each request, looked up by id: the steps indexed once by the requests they name
     *     (a panel asks about every planned request, and scanning every step for each was quadratic), or, from a
     *     Policy-Base that gives lines only, the lines that speak of "request N"
     */
    public static java.util.function.LongFunction<List<String>> index(List<ExplanationStep> steps) {
        if (steps.stream().anyMatch(s -> !s.requestIds().isEmpty())) {
            java.util.Map<Long, List<String>> byId = new java.util.HashMap<>();
            for (ExplanationStep s : steps) {
                for (long id : new java.util.LinkedHashSet<>(s.requestIds())) {
                    byId.computeIfAbsent(id, k -> new java.util.ArrayList<>()).add(s.text());
                }
            }
            return id -> List.copyOf(byId.getOrDefault(id, List.of()));
        }
        return id -> lines(id, steps);
    }

    private static List<String> lines(long requestId, List<ExplanationStep> steps) {
        String name = "request " + requestId;
        return steps.stream().map(ExplanationStep::text).filter(l -> l.startsWith(name + " ")
                || l.contains(" " + name + " ") || l.endsWith(" " + name)).toList();
    }
}
