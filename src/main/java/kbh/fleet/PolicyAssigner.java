package kbh.fleet;

import java.util.List;
import kbh.planner.FleetPolicy;
import kbh.planner.SettingContract;

/** The Policy-Base's fleet policy, fleet_policy:assignment/4: the rule a fleet runs. */
public record PolicyAssigner(FleetPolicy policy) implements Assigner {
    @Override
    public String name() {
        return "fleet policy";
    }

    @Override
    public List<FleetPolicy.Decision> assign(List<SettingContract.Req> requests, List<FleetPolicy.Robot> robots,
            List<FleetPolicy.Travel> travel) {
        return policy.assign(requests, robots, travel);
    }
}
