package kbh.hri;

import java.util.List;
import java.util.Locale;
import java.util.Optional;
import kbh.controller.PathPlanner;
import kbh.sim.RobotState;
import kbh.world.Place;
import kbh.world.Point2;

/**
 * The HRI Panel's progress line: "going to Female Ward, 62 %", the share of
 * the path to the current target already driven, from the path still to go.
 */
public final class ProgressLine {
    /**
     * Its own planner on the Controller's map: the Controller's planner belongs to the robot
     * controller thread (it keeps per-plan state), the grid itself is read-only.
     */
    private final PathPlanner planner;
    private Place target;
    private double total;
    /** The robot's pose at the latest event that begins a leg. */
    private RobotState legStart;
    /** Events after which the robot sets off: a new target, or (hospital) the way back to the start. */
    private static final java.util.Set<kbh.util.EventKind> LEG_EVENTS = java.util.Set.of(kbh.util.EventKind.LEG,
            kbh.util.EventKind.SERVICE_COMPLETED, kbh.util.EventKind.SERVICE_FAILED, kbh.util.EventKind.CANCELLED);

    public ProgressLine(kbh.controller.OccupancyGrid grid) {
        this.planner = new PathPlanner(grid);
    }

    /** Notes where the robot stands when an event that begins a leg happens (on the thread that adds it). */
    public synchronized void eventAt(kbh.util.EventKind kind, RobotState robot) {
        if (LEG_EVENTS.contains(kind)) {
            legStart = robot;
        }
    }

    /**
     * @param target where the robot is driving, or null
     * @param robot the robot's pose now
     * @return the percentage of the way done (0..100), or -1 when the robot is not driving
     */
    public synchronized int percent(Place target, RobotState robot) {
        if (target == null) {
            this.target = null;
            return -1;
        }
        double left = remaining(target, robot);
        if (!target.equals(this.target)) {
            // A new leg: its length is the path from where the robot stood when it began.
            this.target = target;
            total = Math.max(legStart == null ? left : remaining(target, legStart), 1e-6);
        }
        total = Math.max(total, left);
        return (int) Math.round(Math.max(0, Math.min(100, 100 * (1 - left / total))));
    }

    /** @return "going to Female Ward, 62 %", or the activity when the robot is not driving */
    public String describe(Place target, RobotState robot, String activity) {
        int p = percent(target, robot);
        if (p < 0) {
            return activity;
        }
        // The start point may be labelled "in front of Nurses Room": say where the robot returns to, not "to in front of".
        String verb = activity != null && activity.startsWith("returning") ? "returning to the start point, " : "going to ";
        return String.format(Locale.ROOT, "%s%s, %d %%", verb, target.label() != null ? target.label() : target.name(), p);
    }

    private double remaining(Place target, RobotState robot) {
        Optional<List<Point2>> path = planner.plan(robot.x(), robot.y(), target.x(), target.y());
        if (path.isEmpty()) {
            return Math.hypot(target.x() - robot.x(), target.y() - robot.y());
        }
        double d = 0;
        double x = robot.x();
        double y = robot.y();
        for (Point2 p : path.get()) {
            d += Math.hypot(p.x() - x, p.y() - y);
            x = p.x();
            y = p.y();
        }
        return d;
    }
}
