package kbh.fleet;

import java.util.List;
import kbh.planner.FleetPolicy;

/** Looks up a leg's time in the table the fleet gives its rule (0 from a place to itself or where none is known). */
final class Travel {
    private Travel() {
    }

    static double seconds(List<FleetPolicy.Travel> table, String from, String to) {
        if (from == null || from.equals(to)) {
            return 0;
        }
        for (FleetPolicy.Travel t : table) {
            if (t.from().equals(from) && t.to().equals(to)) {
                return t.seconds();
            }
        }
        return 0;
    }
}
