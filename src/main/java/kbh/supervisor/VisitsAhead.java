package kbh.supervisor;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import kbh.service.TaskRef;
import kbh.service.Visit;

/**
 * The visits still to make, as the robot will make them. A plan that changes
 * while a leg is driven puts the visit under way wherever the new order has
 * its tasks, but the robot finishes that visit first (plans change at task
 * boundaries): it is listed first, with the tasks of it still planned, and they are not listed twice.
 */
final class VisitsAhead {
    private VisitsAhead() {
    }

    /**
     * @param underWay the visit being made now, or null
     * @param planned the visits of the plan in force, in its order
     */
    static List<Visit> of(Visit underWay, List<Visit> planned) {
        if (underWay == null || (!planned.isEmpty() && planned.get(0).equals(underWay))) {
            return planned;
        }
        Set<TaskRef> doing = new HashSet<>(underWay.tasks());
        List<TaskRef> stillPlanned = planned.stream().flatMap(v -> v.tasks().stream()).filter(doing::contains).toList();
        if (stillPlanned.isEmpty()) {
            return planned; // every task of the visit was withdrawn: the leg is being called off
        }
        List<Visit> out = new ArrayList<>(List.of(new Visit(underWay.place(), underWay.tasks().stream()
                .filter(stillPlanned::contains).toList(), underWay.again())));
        for (Visit v : planned) {
            List<TaskRef> rest = v.tasks().stream().filter(t -> !doing.contains(t)).toList();
            if (!rest.isEmpty()) {
                out.add(rest.size() == v.tasks().size() ? v : new Visit(v.place(), rest, v.again()));
            }
        }
        return List.copyOf(out);
    }
}
