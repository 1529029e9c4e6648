package kbh.controller;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import kbh.sim.LaserScan;
import kbh.sim.RobotState;
import kbh.sim.SimWorld;
import kbh.world.Point2;

/**
 * One navigation leg of the Controller, ticked: {@link #begin} plans it, each {@link #tick} decides the drive of one
 * physics step (or says the leg has ended), {@link #step} takes that step. Its state lives here so the Controller
 * itself stays reusable; whoever owns the robot controller thread ticks it (the Service Coordinator's drive
 * command, or {@link Controller#goTo}).
 */
public final class Leg {
    private static final double ARRIVE_TOLERANCE = 0.08;
    private static final double WAYPOINT_TOLERANCE = 0.35;
    private static final double TURN_IN_PLACE = Math.toRadians(35);
    private static final double HEADING_GAIN = 2.0;
    /** Laser obstacle stop: halt when an unmapped obstacle is this close ahead, slow down from SLOW_GAP. */
    private static final double STOP_GAP = 0.5;
    private static final double SLOW_GAP = 1.5;
    private static final double CREEP = 0.05;
    private static final double CORRIDOR_HALF_WIDTH = SimWorld.ROBOT_RADIUS + 0.2;
    /** A laser hit this close to a mapped wall is the wall, not an obstacle to stop for. */
    private static final double MAPPED = 0.2;
    private static final double STALL_NO_PROGRESS = 10;
    private static final double STALL_CONTACT = 1.5;
    private static final double OBSTACLE_PATIENCE = 30;
    /** After waiting this long for an obstacle ahead, plan a detour around it. */
    private static final double DETOUR_AFTER = 3;
    private static final double PROGRESS_STEP = 0.3;
    private static final int MAX_RECOVERIES = 3;
    private static final double BACKUP_TIME = 1.0;
    private static final double BACKUP_SPEED = -0.25;
    private static final int TRAJECTORY_EVERY = 5;
    /** Steps at most that the robot takes to come to rest on arrival. */
    private static final int SETTLE_STEPS = 40;

    private final Controller controller;
    private final SimWorld sim;
    private final PathPlanner planner;
    private final double gx;
    private final double gy;
    private final String goalName;
    private final double startTime;
    private final List<Point2> trajectory = new ArrayList<>();
    private final Controller.Pacer pacer;
    private List<Point2> waypoints;
    private int next;
    private double driven;
    private double activeTime;
    private double anchorX;
    private double anchorY;
    private double noProgress;
    private double contactTime;
    private double obstacleWait;
    private double backingUp;
    private int recoveries;
    private double lastX;
    private double lastY;
    private long stepCount;
    private LaserScan checkedScan;
    private double obstacleGap = Double.POSITIVE_INFINITY;
    private final List<Point2> unmapped = new ArrayList<>();
    private double nextDetour = DETOUR_AFTER;
    /** The nearest laser point in the robot's lane ahead, of the last scan looked at; null when the lane is clear. */
    private Point2 blocker;
    private final GiveWay giveWay = new GiveWay();
    /**
     * Held by another robot of the fleet that this one does not give way to: this robot has the right of way (the
     * other gives way), or the other drives no leg. It waits, and the wait is no stall.
     */
    private boolean waitingForRobot;
    /** How long the robot has waited so for another robot; past ROBOT_PATIENCE it gives way all the same. */
    private double robotWait;
    /**
     * Seconds a robot with the right of way waits for another before it too gives way: three robots in a corridor
     * can hold each other in a ring that no right of way undoes, and one of them stepping aside does.
     */
    private static final double ROBOT_PATIENCE = 3 * GiveWay.AFTER;
    /** Whether the last drive step waited for someone in the lane ahead. */
    private boolean heldByObstacle;
    /** Steps taken to come to rest at the goal, or -1 while the robot is still on its way. */
    private int settling = -1;

    Leg(Controller controller, double gx, double gy, String goalName) {
        this.controller = controller;
        this.sim = controller.sim();
        this.planner = controller.planner();
        this.startTime = sim.time();
        this.pacer = controller.new Pacer();
        this.gx = gx;
        this.gy = gy;
        this.goalName = goalName;
    }

    /**
     * Plans the leg's path from where the robot stands.
     *
     * @return UNREACHABLE when the map has no path, else null: tick the leg from now on
     */
    public NavResult begin() {
        sim.setDriving(true);
        sim.resetClosestApproach();
        RobotState s = sim.robotState();
        lastX = s.x();
        lastY = s.y();
        anchorX = s.x();
        anchorY = s.y();
        trajectory.add(new Point2(s.x(), s.y()));
        Optional<List<Point2>> path = planner.plan(s.x(), s.y(), gx, gy);
        if (path.isEmpty()) {
            return result(NavOutcome.UNREACHABLE, "no path to " + goalName + " on the map");
        }
        setWaypoints(path.get());
        return null;
    }

    /**
     * Decides the drive of the next physics step: one tick of the leg.
     *
     * @return the leg's result when it has ended (arrived, blocked, aborted), with no step to take; else null, and
     *     the caller steps the world once ({@link #step})
     */
    public NavResult tick() {
        if (settling >= 0) {
            // Come to rest where we are: the robot localizes itself, nothing is snapped.
            if (settling < SETTLE_STEPS && (Math.abs(sim.robotState().v()) > 1e-3
                    || Math.abs(sim.robotState().w()) > 1e-3)) {
                settling++;
                sim.command(0, 0);
                return null;
            }
            sim.command(0, 0);
            return arrived();
        }
        if (controller.takeAbort()) {
            sim.command(0, 0);
            return result(NavOutcome.ABORTED, "aborted on the way to " + goalName);
        }
        if (sim.isEmergencyStopped()) {
            // Braked: time passes and people walk, but stall clocks stand still.
            sim.command(0, 0);
            return null;
        }
        if (activeTime > Controller.LEG_TIME_LIMIT) {
            sim.command(0, 0);
            return result(NavOutcome.BLOCKED, String.format(Locale.ROOT,
                    "time limit of %.0f s reached on the way to %s", Controller.LEG_TIME_LIMIT, goalName));
        }
        RobotState s = sim.robotState();
        if (backingUp > 0) {
            sim.command(BACKUP_SPEED, 0);
            backingUp -= SimWorld.DT;
            if (backingUp <= 0 && !replan(s)) {
                return result(NavOutcome.BLOCKED, "stalled and found no path from here to " + goalName);
            }
        } else if (giveWay.waiting()) {
            obstacleAhead(s); // looks at the newest scan: has the person gone by?
            sim.command(0, giveWay.faceTurnRate(s, SimWorld.MAX_TURN_RATE / 2));
            if (giveWay.mayGo(unmapped, SimWorld.DT) && !replan(s)) {
                return result(NavOutcome.BLOCKED, "gave way to a person and found no path from there to " + goalName);
            }
        } else if (!giveWay.movingAside()
                && (Math.hypot(gx - s.x(), gy - s.y()) < ARRIVE_TOLERANCE || passedGoal(s))) {
            settling = 0;
            return tick();
        } else {
            drive(s);
            SimWorld.OtherRobot other = heldByObstacle ? robotAt(blocker) : null;
            boolean forRobot = waitsForRobot(other);
            robotWait = forRobot ? robotWait + SimWorld.DT : 0;
            // A robot that stands is waited for as long as the leg may; one that drives, until patience runs out.
            waitingForRobot = forRobot && (!other.driving() || robotWait < ROBOT_PATIENCE);
            if (giveWay.movingAside()) {
                giveWay.reachedRefuge(s, SimWorld.DT);
            } else if (!waitingForRobot && giveWay.heldTooLong(s, heldByObstacle, SimWorld.DT)) {
                if (giveWay.exhausted()) {
                    sim.command(0, 0);
                    return result(NavOutcome.BLOCKED, String.format(Locale.ROOT,
                            "someone stays in the way: the robot gave way %d times and an obstacle still kept it"
                                    + " waiting for %.0f s, on the way to %s", GiveWay.MAX_TIMES, GiveWay.AFTER,
                            goalName));
                }
                // Giving way to a robot of the fleet is not counted against the leg: it drives on once passed.
                giveWay.start(planner, s, blocker, List.copyOf(unmapped), other == null).ifPresent(p -> {
                    setWaypoints(p);
                    next = 0;
                });
            }
            String stall = stallReason(s);
            if (stall != null) {
                recoveries++;
                if (recoveries > MAX_RECOVERIES) {
                    sim.command(0, 0);
                    return result(NavOutcome.BLOCKED, stall + " " + MAX_RECOVERIES
                            + " recoveries failed on the way to " + goalName);
                }
                backingUp = BACKUP_TIME;
                sim.command(BACKUP_SPEED, 0);
            }
        }
        activeTime += SimWorld.DT;
        return null;
    }

    /** @return the other robot of the fleet whose body this laser point lies on, or null (a person, or none) */
    private SimWorld.OtherRobot robotAt(Point2 p) {
        if (p == null) {
            return null;
        }
        for (SimWorld.OtherRobot o : sim.otherRobots()) {
            if (Math.hypot(o.state().x() - p.x(), o.state().y() - p.y()) < SimWorld.ROBOT_RADIUS + 0.15) {
                return o;
            }
        }
        return null;
    }

    /**
     * Between two robots that drive one gives way, or both would step aside and meet again: the robot first in the
     * world file keeps the right of way and waits while the other gives way. Nobody gives way to a robot that
     * drives no leg (it stands at a place, at its start, or braked): stepping aside would not move it; the detours
     * go round it, and where none does the robot waits for it to drive off.
     */
    private boolean waitsForRobot(SimWorld.OtherRobot other) {
        if (other == null) {
            return false;
        }
        return !other.driving() || sim.rank() < other.rank();
    }

    /** The goal lies behind the robot and close: it drove over it. */
    private boolean passedGoal(RobotState s) {
        double d = Math.hypot(gx - s.x(), gy - s.y());
        return next >= waypoints.size() - 1 && d < 0.2
                && Math.abs(headingError(s, gx, gy)) > Math.PI / 2;
    }

    private NavResult arrived() {
        RobotState f = sim.robotState();
        double err = Math.hypot(gx - f.x(), gy - f.y());
        String gaveWay = giveWay.times() == 0 ? ""
                : "; gave way to a person " + (giveWay.times() == 1 ? "once" : giveWay.times() + " times");
        return result(NavOutcome.ARRIVED, String.format(Locale.ROOT,
                "arrived at %s; localized at (%.2f, %.2f), %.2f m from the place%s", goalName, f.x(), f.y(), err, gaveWay));
    }

    private void drive(RobotState s) {
        Point2 wp = waypoints.get(next);
        boolean last = next == waypoints.size() - 1;
        double d = Math.hypot(wp.x() - s.x(), wp.y() - s.y());
        while (!last && d < WAYPOINT_TOLERANCE) {
            next++;
            controller.showRouteFrom(next);
            wp = waypoints.get(next);
            last = next == waypoints.size() - 1;
            d = Math.hypot(wp.x() - s.x(), wp.y() - s.y());
        }
        double e = headingError(s, wp.x(), wp.y());
        double w;
        double v;
        if (Math.abs(e) > TURN_IN_PLACE && !(last && d < 0.3)) {
            // Turn in place, easing off so the turn stops on the heading (90 deg/s^2 limit).
            double wMax = Math.sqrt(2 * SimWorld.MAX_TURN_ACCEL * Math.abs(e)) * 0.8;
            w = Math.copySign(Math.min(SimWorld.MAX_TURN_RATE, Math.min(wMax, HEADING_GAIN * Math.abs(e))), e);
            v = 0;
        } else {
            w = HEADING_GAIN * e;
            v = SimWorld.MAX_SPEED * Math.max(0.2, 1 - Math.abs(e) / TURN_IN_PLACE);
            double brakeDist = last ? d - 0.03 : d;
            double vCorner = last ? 0 : SimWorld.MAX_SPEED * Math.max(0, 1 - turnAt(next) / Math.toRadians(60));
            v = Math.min(v, Math.sqrt(vCorner * vCorner + 2 * SimWorld.MAX_ACCEL * 0.8 * Math.max(0, brakeDist)));
        }
        double gap = obstacleAhead(s);
        double vObstacle = gap < SLOW_GAP ? SimWorld.MAX_SPEED * (gap - STOP_GAP) / (SLOW_GAP - STOP_GAP) : v;
        // Held by someone in the lane ahead (turning in place with the lane clear is not being held).
        heldByObstacle = gap < SLOW_GAP && (gap < STOP_GAP || vObstacle < CREEP);
        // Creeping towards someone is waiting for them, not progress.
        if (gap < STOP_GAP || vObstacle < CREEP) {
            v = 0;
            obstacleWait += SimWorld.DT;
            if (obstacleWait >= nextDetour && !giveWay.movingAside()) {
                // Someone stands in the way: go round them if the map leaves room, else keep waiting.
                nextDetour += DETOUR_AFTER;
                planner.plan(s.x(), s.y(), gx, gy, List.copyOf(unmapped)).ifPresent(p -> {
                    setWaypoints(p);
                    next = 0;
                });
            }
        } else {
            obstacleWait = 0;
            nextDetour = DETOUR_AFTER;
            v = Math.min(v, vObstacle);
        }
        sim.command(v, w);
    }

    /** @return the turn at waypoint i towards waypoint i+1, radians */
    private double turnAt(int i) {
        if (i + 1 >= waypoints.size()) {
            return 0;
        }
        Point2 a = i == 0 ? new Point2(lastX, lastY) : waypoints.get(i - 1);
        Point2 b = waypoints.get(i);
        Point2 c = waypoints.get(i + 1);
        double h1 = Math.atan2(b.y() - a.y(), b.x() - a.x());
        double h2 = Math.atan2(c.y() - b.y(), c.x() - b.x());
        return Math.abs(wrap(h2 - h1));
    }

    /** @return the gap to the nearest unmapped obstacle in the robot's lane ahead (the laser's view), metres */
    private double obstacleAhead(RobotState s) {
        LaserScan scan = sim.laserScan();
        if (scan == null) {
            return Double.POSITIVE_INFINITY;
        }
        if (scan == checkedScan) {
            return obstacleGap;
        }
        checkedScan = scan;
        unmapped.clear();
        blocker = null;
        double best = Double.POSITIVE_INFINITY;
        double cos = Math.cos(s.yaw());
        double sin = Math.sin(s.yaw());
        for (int i = 0; i < scan.count(); i++) {
            double r = scan.range(i);
            if (r >= scan.maxRange() - 1e-3) {
                continue;
            }
            double a = scan.yaw() + scan.relativeAngle(i);
            double px = scan.x() + r * Math.cos(a);
            double py = scan.y() + r * Math.sin(a);
            if (planner.grid().clearanceAt(px, py) < MAPPED) {
                continue;
            }
            unmapped.add(new Point2(px, py));
            double dx = px - s.x();
            double dy = py - s.y();
            double fx = cos * dx + sin * dy;
            double ly = -sin * dx + cos * dy;
            if (fx > 0 && Math.abs(ly) < CORRIDOR_HALF_WIDTH && fx - SimWorld.ROBOT_RADIUS < best) {
                best = fx - SimWorld.ROBOT_RADIUS;
                blocker = unmapped.get(unmapped.size() - 1);
            }
        }
        obstacleGap = best;
        return best;
    }

    private String stallReason(RobotState s) {
        contactTime = sim.inContact() ? contactTime + SimWorld.DT : 0;
        if (obstacleWait > 0) {
            // Waiting for a person to pass is not a stall, unless it lasts too long; waiting for a robot that gives
            // way, or that stands on the goal, lasts as long as the leg may.
            noProgress = 0;
            return obstacleWait > OBSTACLE_PATIENCE && !waitingForRobot
                    ? String.format(Locale.ROOT, "an obstacle stood in the way for %.0f s;", OBSTACLE_PATIENCE) : null;
        }
        if (Math.hypot(s.x() - anchorX, s.y() - anchorY) > PROGRESS_STEP) {
            anchorX = s.x();
            anchorY = s.y();
            noProgress = 0;
        } else {
            noProgress += SimWorld.DT;
        }
        if (contactTime > STALL_CONTACT) {
            return "stalled against an obstacle;";
        }
        if (noProgress > STALL_NO_PROGRESS) {
            return String.format(Locale.ROOT, "no progress for %.0f s;", STALL_NO_PROGRESS);
        }
        return null;
    }

    private boolean replan(RobotState s) {
        giveWay.cancel();
        contactTime = 0;
        noProgress = 0;
        obstacleWait = 0;
        anchorX = s.x();
        anchorY = s.y();
        Optional<List<Point2>> path = planner.plan(s.x(), s.y(), gx, gy);
        if (path.isEmpty()) {
            return false;
        }
        setWaypoints(path.get());
        next = 0;
        return true;
    }

    /** The path followed from now on; the Controller shows it to whoever draws the route. */
    private void setWaypoints(List<Point2> path) {
        waypoints = path;
        controller.showRoute(path);
    }

    /** Steps the world once with the drive this tick decided, and follows the robot's path. */
    public void step() {
        controller.stepOnce(pacer);
        RobotState s = sim.robotState();
        driven += Math.hypot(s.x() - lastX, s.y() - lastY);
        lastX = s.x();
        lastY = s.y();
        if (++stepCount % TRAJECTORY_EVERY == 0) {
            trajectory.add(new Point2(s.x(), s.y()));
        }
    }

    private NavResult result(NavOutcome outcome, String reason) {
        sim.setDriving(false);
        controller.clearRoute();
        RobotState f = sim.robotState();
        trajectory.add(new Point2(f.x(), f.y()));
        return new NavResult(outcome, startTime, sim.time(), driven, sim.closestApproach(), f,
                Math.hypot(gx - f.x(), gy - f.y()), reason, trajectory);
    }

    private static double headingError(RobotState s, double x, double y) {
        return wrap(Math.atan2(y - s.y(), x - s.x()) - s.yaw());
    }

    private static double wrap(double a) {
        return Math.atan2(Math.sin(a), Math.cos(a));
    }
}
