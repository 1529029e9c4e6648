package kbh.cli;

import java.util.EnumSet;
import java.util.List;
import java.util.Set;

/**
 * Which policy questions two folders answer differently for one case. A case may differ in more than one. The first
 * three change the plan: what the robot would do. The last two change only its words: both folders plan the case
 * alike (the same refusals too), and say why differently; they are counted apart, not as differences.
 */
enum PlanDifference {
    /** The requests (receivers) both folders plan are served in another order: the priority or seniority policy. */
    ORDER("order", true, "the requests both folders plan come in another order",
            "the receivers both folders serve come in another order"),
    /** Something one folder plans the other refuses: who may request what, for whom, from where. */
    REFUSALS("refusals", true, "a request planned by one folder is refused by the other",
            "the set is planned by one folder and refused by the other"),
    /** Both plan the same, and go to other places: the location ids (hospital), the visits and rooms (office). */
    VISITS("visits", true, "a request both folders plan goes between other places",
            "the robot makes other visits or goes to other rooms"),
    /** Both refuse the same, for reasons said differently. */
    REASONS("reasons", false, "both folders refuse the same requests, saying why differently",
            "both folders refuse the set, saying why differently"),
    /** The explanations differ (HospitalPlanner.explanation, OfficePlanner.explain): a rank's name, say. */
    WHY("why", false, "the folders explain the plan differently", "the folders explain the plan differently");

    private final String word;
    private final boolean plan;
    private final String requestsMeaning;
    private final String objectsMeaning;

    PlanDifference(String word, boolean plan, String requestsMeaning, String objectsMeaning) {
        this.word = word;
        this.plan = plan;
        this.requestsMeaning = requestsMeaning;
        this.objectsMeaning = objectsMeaning;
    }

    /** @return the question's name in the report: "order" */
    String word() {
        return word;
    }

    /** @return true when a difference in this question changes what the robot would do */
    boolean changesThePlan() {
        return plan;
    }

    /** @return what a difference in this question means, in the words of a setting of requests or of objects */
    String meaning(boolean objects) {
        return objects ? objectsMeaning : requestsMeaning;
    }

    /** @return the questions a and b answer differently; empty when they plan the case alike */
    static Set<PlanDifference> between(DiffMessages.Answer a, DiffMessages.Answer b) {
        Set<PlanDifference> out = EnumSet.noneOf(PlanDifference.class);
        if (!commonOrder(a.order(), b.order()).equals(commonOrder(b.order(), a.order()))) {
            out.add(ORDER);
        }
        if (!a.refused().keySet().equals(b.refused().keySet())) {
            out.add(REFUSALS);
        } else {
            if (!a.refused().equals(b.refused())) {
                out.add(REASONS);
            }
            if (!a.visits().equals(b.visits())) {
                out.add(VISITS);
            }
        }
        if (!a.why().equals(b.why())) {
            out.add(WHY);
        }
        return out;
    }

    /** @return the items of mine that the other also plans, in my order */
    private static List<String> commonOrder(List<String> mine, List<String> other) {
        return mine.stream().filter(other::contains).toList();
    }
}
