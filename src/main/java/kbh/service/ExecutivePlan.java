package kbh.service;

import java.util.List;

/**
 * The Executive Planner's answer: the visits the robot will make, in order,
 * and the requests they serve. It is both what is printed and what is
 * driven. A plan the Policy-Base refuses as a whole (the office's "too many
 * confidential receivers") has no visits and says why.
 *
 * @param order request ids in the order the plan serves them
 * @param visits the visits, in order
 * @param refusal why the Policy-Base refuses the plan, or null
 * @param summary the plan in the setting's words, for the timeline
 */
public record ExecutivePlan(List<Long> order, List<Visit> visits, String refusal, String summary) {
    /** The plan of nothing. */
    public static final ExecutivePlan EMPTY = new ExecutivePlan(List.of(), List.of(), null, "nothing to do");

    public ExecutivePlan {
        order = List.copyOf(order);
        visits = List.copyOf(visits);
    }

    /** @return true when the Policy-Base accepts the plan */
    public boolean valid() {
        return refusal == null;
    }
}
