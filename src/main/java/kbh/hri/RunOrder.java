package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import kbh.service.Visit;

/**
 * The order in which the robot will serve the requests, read from the visits
 * it will make (the visit under way first), said in words: "request 2 (under
 * way), then request 3, then request 1". Where the plan in force puts another
 * request first, it says why the one under way is finished first.
 */
final class RunOrder {
    private final List<List<Long>> groups;
    private final boolean firstUnderWay;
    private final List<Long> planOrder;

    private RunOrder(List<List<Long>> groups, boolean firstUnderWay, List<Long> planOrder) {
        this.groups = groups;
        this.firstUnderWay = firstUnderWay;
        this.planOrder = planOrder;
    }

    /**
     * @param ahead the visits still to make, the one under way first
     * @param underWay the visit under way, or null
     * @param planOrder the request order of the plan in force over these visits; none where the plan in force is
     *     the next round's (the office), which the round under way does not follow
     */
    static RunOrder of(List<Visit> ahead, Visit underWay, List<Long> planOrder) {
        List<List<Long>> groups = new ArrayList<>();
        for (Visit v : ahead) {
            List<Long> ids = ids(v);
            if (groups.isEmpty() || !groups.get(groups.size() - 1).equals(ids)) {
                groups.add(ids);
            }
        }
        // The first visit ahead is the one under way, or what is left of it after a cancel took some of its tasks.
        boolean first = underWay != null && !ahead.isEmpty() && ahead.get(0).place().equals(underWay.place())
                && underWay.tasks().containsAll(ahead.get(0).tasks());
        return new RunOrder(groups, first, planOrder);
    }

    /** @return "request 2" or "requests 1, 2" for the requests a visit serves */
    static String requests(Visit v) {
        return words(ids(v));
    }

    private static List<Long> ids(Visit v) {
        return v.tasks().stream().map(t -> t.requestId()).distinct().toList();
    }

    private static String words(List<Long> ids) {
        List<String> s = ids.stream().map(String::valueOf).toList();
        return (ids.size() == 1 ? "request " : "requests ") + String.join(", ", s);
    }

    /** @return the status and why lines: the order, and why the request under way goes first if the plan differs */
    List<String> lines() {
        if (groups.isEmpty()) {
            return List.of();
        }
        List<String> parts = new ArrayList<>();
        for (int i = 0; i < groups.size(); i++) {
            parts.add(words(groups.get(i)) + (i == 0 && firstUnderWay ? " (under way)" : ""));
        }
        List<String> out = new ArrayList<>(List.of("in this order: " + String.join(", then ", parts)));
        if (firstUnderWay && !planOrder.isEmpty() && !groups.get(0).contains(planOrder.get(0))) {
            out.add(words(groups.get(0)) + (groups.get(0).size() == 1 ? " goes" : " go")
                    + " first although the plan in force puts request " + planOrder.get(0)
                    + " first: the robot was already on its way, and a new plan takes effect when the task under way"
                    + " is done");
        }
        return out;
    }

    /** @return where one request stands in the order ("request 1 is served 3rd of 3, after ..."), or null */
    String placeOf(long id) {
        for (int i = 0; i < groups.size(); i++) {
            if (groups.get(i).contains(id)) {
                if (i == 0) {
                    return "request " + id + " is served " + (firstUnderWay ? "now (under way)" : "next");
                }
                List<String> before = new ArrayList<>();
                for (int j = 0; j < i; j++) {
                    before.add(words(groups.get(j)));
                }
                return "request " + id + " is served after " + String.join(", then ", before);
            }
        }
        return null;
    }
}
