package kbh.fleet;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import kbh.planner.FleetPolicy;
import kbh.planner.SettingContract;

/**
 * The benchmark's baseline in the manner of Open-RMF's bidding: in arrival order, each request goes to the robot
 * that would finish it first after everything it holds (its queue's end, then the legs to the start and on to the
 * end), whoever asks. Only which robot may carry what (fleet_policy's may_carry/2) is the Policy-Base's.
 */
public record CostOnlyAssigner(FleetPolicy policy) implements Assigner {
    @Override
    public String name() {
        return "cost only";
    }

    @Override
    public List<FleetPolicy.Decision> assign(List<SettingContract.Req> requests, List<FleetPolicy.Robot> robots,
            List<FleetPolicy.Travel> travel) {
        Map<String, Double> freeAt = new HashMap<>(); // when each robot is free, seconds from now, and where
        Map<String, String> freePlace = new HashMap<>();
        for (FleetPolicy.Robot r : robots) {
            freeAt.put(r.name(), r.freeSeconds());
            freePlace.put(r.name(), r.freePlace());
        }
        List<FleetPolicy.Decision> out = new ArrayList<>();
        for (SettingContract.Req q : Assigner.inArrivalOrder(requests)) {
            String best = null;
            double bestFinish = Double.POSITIVE_INFINITY;
            for (FleetPolicy.Robot r : robots) {
                if (r.stoppedWhy() != null || !policy.mayCarry(r.name(), q.service())) {
                    continue;
                }
                double finish = freeAt.get(r.name()) + Travel.seconds(travel, freePlace.get(r.name()), q.from())
                        + Travel.seconds(travel, q.from(), q.to());
                if (finish < bestFinish) {
                    best = r.name();
                    bestFinish = finish;
                }
            }
            if (best == null) {
                out.add(new FleetPolicy.Decision(q.id(), null, "no robot may take request " + q.id() + " now"));
                continue;
            }
            freeAt.put(best, bestFinish);
            freePlace.put(best, q.to());
            out.add(new FleetPolicy.Decision(q.id(), best, String.format(Locale.ROOT, "request %d went to %s: it"
                    + " finishes it first, in about %.0f s (cost only)", q.id(), best, bestFinish)));
        }
        return out;
    }
}
