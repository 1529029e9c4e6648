package kbh.server;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import kbh.planner.FleetPolicy;
import kbh.planner.SettingContract;
import kbh.server.store.RequestPool;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.Request;
import kbh.world.WorldModel;

/**
 * The fleet policy over robots in processes of their own (kbh serve --store ... --robot NAME): each robot reports
 * where its next work can begin and what it holds to the shared database, and the process that takes a request in
 * asks the Policy-Base's fleet policy with every robot that reported within a lease, as one process's fleet asks it
 * with its robots. The policy's words go with the request; the robot it names is reserved the request.
 */
final class PoolFleet {
    private final RequestPool pool;
    private final FleetPolicy policy;
    private final ExecutiveSupervisor es;
    private final WorldModel world;

    /** @param es this process's robot, whose memory gives the legs' durations */
    PoolFleet(RequestPool pool, FleetPolicy policy, ExecutiveSupervisor es, WorldModel world) {
        this.pool = pool;
        this.policy = policy;
        this.es = es;
        this.world = world;
    }

    /**
     * Says where this robot stands and what it holds, for the other processes' decisions, and what their panels
     * show of it.
     *
     * @param view the robot as a panel shows it (JSON)
     */
    void report(String name, String stoppedWhy, String view) {
        FleetPolicy.Robot me = kbh.fleet.Fleet.weigh(name, stoppedWhy, es, world);
        pool.report(name, stoppedWhy, me.startPlace(), me.startSeconds(), me.held().stream().map(h -> h.id() + "|"
                + h.by() + "|" + h.endPlace() + "|" + h.endSeconds()).toList(), view);
    }

    /** @return the fleet policy's decision about a new request, with every robot as it last reported */
    FleetPolicy.Decision decide(long id, String service, String by, String forId, String from, String to) {
        List<FleetPolicy.Robot> robots = new ArrayList<>();
        Set<String> places = new HashSet<>(java.util.Arrays.asList(from, to));
        for (RequestPool.Reported r : pool.robots(PoolClaims.LEASE_MS)) {
            List<FleetPolicy.Held> held = new ArrayList<>();
            for (String line : r.held()) {
                String[] f = line.split("\\|", 4);
                held.add(new FleetPolicy.Held(Long.parseLong(f[0]), f[1], f[2],
                        Math.max(0, Double.parseDouble(f[3]) - r.ageSeconds())));
                places.add(f[2]);
            }
            places.add(r.startPlace());
            // Never out on a round: the office's rounds run in one process, not from a shared pool.
            robots.add(new FleetPolicy.Robot(r.name(), r.stoppedWhy(), false, r.startPlace(),
                    Math.max(0, r.startSeconds() - r.ageSeconds()), held));
        }
        List<FleetPolicy.Travel> travel = kbh.fleet.Fleet.travel(places, world, es.etaEstimator());
        return policy.assign(List.of(new SettingContract.Req(id, service, by, forId, from, to, null)), robots, travel)
                .get(0);
    }

    /** @return whether this robot may carry what the request needs (fleet_policy:may_carry/2) */
    boolean mayCarry(String robot, Request r) {
        return policy.mayCarry(robot, r.service());
    }

    /** @return whether a request under way goes to another robot when its robot stops (under_way_when_stopped/2) */
    boolean handsOnWhenStopped(Request r) {
        return policy.handsOnWhenStopped(r.service());
    }
}
