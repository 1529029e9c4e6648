package kbh.fleet;

import java.util.ArrayList;
import java.util.List;
import kbh.planner.FleetPolicy;
import kbh.planner.SettingContract;

/**
 * The benchmark's simplest baseline: in arrival order, each request goes to the next robot in turn that is in
 * service and may carry it (fleet_policy's may_carry/2).
 */
public final class RoundRobinAssigner implements Assigner {
    private final FleetPolicy policy;
    private int next;

    public RoundRobinAssigner(FleetPolicy policy) {
        this.policy = policy;
    }

    @Override
    public String name() {
        return "round robin";
    }

    @Override
    public List<FleetPolicy.Decision> assign(List<SettingContract.Req> requests, List<FleetPolicy.Robot> robots,
            List<FleetPolicy.Travel> travel) {
        List<FleetPolicy.Decision> out = new ArrayList<>();
        for (SettingContract.Req q : Assigner.inArrivalOrder(requests)) {
            String chosen = null;
            for (int k = 0; k < robots.size() && chosen == null; k++) {
                FleetPolicy.Robot r = robots.get((next + k) % robots.size());
                if (r.stoppedWhy() == null && policy.mayCarry(r.name(), q.service())) {
                    chosen = r.name();
                    next = (next + k + 1) % robots.size();
                }
            }
            out.add(new FleetPolicy.Decision(q.id(), chosen, chosen == null
                    ? "no robot may take request " + q.id() + " now"
                    : "request " + q.id() + " went to " + chosen + ": its turn (round robin)"));
        }
        return out;
    }
}
