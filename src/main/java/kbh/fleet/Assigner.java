package kbh.fleet;

import java.util.List;
import kbh.planner.FleetPolicy;
import kbh.planner.SettingContract;

/**
 * A rule that names the robot of each request. The fleet runs the Policy-Base's ({@link PolicyAssigner}); the
 * fleet benchmark weighs it against two rules written in Java that know no priorities, {@link CostOnlyAssigner}
 * and {@link RoundRobinAssigner}. Every rule runs on the fleet's planner lane.
 */
public interface Assigner {
    /** @return the rule's name, for the benchmark's table */
    String name();

    /**
     * @param requests the requests to decide
     * @param robots every robot of the fleet, in the world's order
     * @param travel the travel times between the places involved
     * @return one decision per request, in the order decided
     */
    List<FleetPolicy.Decision> assign(List<SettingContract.Req> requests, List<FleetPolicy.Robot> robots,
            List<FleetPolicy.Travel> travel);

    /** @return the requests in the order they arrived (their ids): how a rule that knows no priorities takes them */
    static List<SettingContract.Req> inArrivalOrder(List<SettingContract.Req> requests) {
        return requests.stream().sorted(java.util.Comparator.comparingLong(SettingContract.Req::id)).toList();
    }
}
