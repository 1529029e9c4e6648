package kbh.controller;

import java.util.List;
import java.util.Optional;
import kbh.sim.RobotState;
import kbh.world.Point2;

/**
 * How a navigation leg of the Controller ends a standoff with a person: when someone has kept the
 * robot waiting for {@link #AFTER} seconds (short creeps forward included) the robot steps aside,
 * off the line between them, faces where the person stood and waits until they have gone by;
 * then the leg re-plans to its goal. A person who turns back (the walkers do after a while) ends
 * the standoff before that. Bounded: at most {@link #MAX_TIMES} a leg, each move aside and each
 * wait with its own time limit, so that a leg never waits for ever.
 */
final class GiveWay {
    /** Seconds of being held by someone ahead before the robot gives way; longer than a walker's patience. */
    static final double AFTER = 8;
    /** How often a leg gives way before it reports the way blocked. */
    static final int MAX_TIMES = 3;
    /** A hold ends when the way has been clear this long, or the robot got this far from where it began. */
    private static final double CLEAR_FOR = 2;
    private static final double MOVED = 1.0;
    /** Where to step aside: this far from the line between the person and the robot, and from the person. */
    private static final double OFF_LINE = 1.0;
    private static final double FROM_PERSON = 1.5;
    /** With no room beside the way (a narrow corridor), back off to this far from the person instead. */
    private static final double BACK_OFF = 2.5;
    /** The longest way to a refuge, in metres of the planner's cost. */
    private static final double SEARCH = 8;
    private static final double AT_REFUGE = 0.3;
    /** Seconds the move aside may take; then the robot waits where it is. */
    private static final double MOVE_LIMIT = 15;
    /** The wait ends once nobody has been within PASSED of where the person stood for PASSED_FOR seconds. */
    private static final double PASSED = 1.5;
    private static final double PASSED_FOR = 1;
    private static final double WAIT_MIN = 3;
    private static final double WAIT_LIMIT = 20;
    private static final double FACE_GAIN = 2.0;

    private enum Phase {
        NONE, MOVING_ASIDE, WAITING
    }

    private Phase phase = Phase.NONE;
    private double held;
    private double clear;
    private double heldFromX;
    private double heldFromY;
    private int times;
    private Point2 person;
    private Point2 refuge;
    private double phaseTime;
    private double passedFor;

    /**
     * Counts how long someone ahead has held the robot; call once a step while driving to the goal.
     *
     * @param waiting whether the robot waits for an obstacle ahead this step
     * @return true when the robot should give way now
     */
    boolean heldTooLong(RobotState s, boolean waiting, double dt) {
        if (held == 0 && waiting) {
            heldFromX = s.x();
            heldFromY = s.y();
        }
        if (Math.hypot(s.x() - heldFromX, s.y() - heldFromY) > MOVED) {
            // Following someone slow down a corridor is progress, not a standoff.
            held = 0;
        }
        if (waiting) {
            held += dt;
            clear = 0;
        } else if ((clear += dt) >= CLEAR_FOR) {
            held = 0;
        }
        return held >= AFTER;
    }

    /** @return whether the robot has given way as often as a leg may */
    boolean exhausted() {
        return times >= MAX_TIMES;
    }

    int times() {
        return times;
    }

    boolean movingAside() {
        return phase == Phase.MOVING_ASIDE;
    }

    boolean waiting() {
        return phase == Phase.WAITING;
    }

    /**
     * Plans the move aside from a person, and counts it.
     *
     * @param blocker   the nearest laser point of the person in the robot's way
     * @param obstacles all laser points not on the map (people), planned around
     * @param counted whether this one counts against the leg's {@link #MAX_TIMES} (a person; not a fleet's robot,
     *     which drives on once it has passed)
     * @return the way to the refuge, or empty when there is no room (the robot keeps waiting)
     */
    Optional<List<Point2>> start(PathPlanner planner, RobotState s, Point2 blocker, List<Point2> obstacles,
            boolean counted) {
        if (counted) {
            times++;
        }
        held = 0;
        clear = 0;
        double d = Math.hypot(s.x() - blocker.x(), s.y() - blocker.y());
        double ux = d > 1e-9 ? (s.x() - blocker.x()) / d : 1;
        double uy = d > 1e-9 ? (s.y() - blocker.y()) / d : 0;
        // The person wants to come through where the robot stands: off that line they can pass.
        Optional<List<Point2>> path = planner.planToNearest(s.x(), s.y(), obstacles, (x, y) ->
                Math.hypot(x - blocker.x(), y - blocker.y()) >= FROM_PERSON
                        && Math.abs(ux * (y - blocker.y()) - uy * (x - blocker.x())) >= OFF_LINE, SEARCH);
        if (path.isEmpty()) {
            double far = Math.max(BACK_OFF, d + MOVED);
            path = planner.planToNearest(s.x(), s.y(), obstacles, (x, y) ->
                    Math.hypot(x - blocker.x(), y - blocker.y()) >= far
                            && ux * (x - blocker.x()) + uy * (y - blocker.y()) > 0, SEARCH);
        }
        path.ifPresent(p -> {
            phase = Phase.MOVING_ASIDE;
            person = blocker;
            refuge = p.get(p.size() - 1);
            phaseTime = 0;
        });
        return path;
    }

    /** While moving aside: @return true once at the refuge or out of time; from then on the robot waits */
    boolean reachedRefuge(RobotState s, double dt) {
        phaseTime += dt;
        if (Math.hypot(s.x() - refuge.x(), s.y() - refuge.y()) < AT_REFUGE || phaseTime >= MOVE_LIMIT) {
            phase = Phase.WAITING;
            phaseTime = 0;
            passedFor = 0;
            return true;
        }
        return false;
    }

    /** While waiting: @return the turn rate that faces where the person stood, so the laser sees them go */
    double faceTurnRate(RobotState s, double maxRate) {
        double e = Math.atan2(person.y() - s.y(), person.x() - s.x()) - s.yaw();
        e = Math.atan2(Math.sin(e), Math.cos(e));
        return Math.max(-maxRate, Math.min(maxRate, FACE_GAIN * e));
    }

    /**
     * While waiting: counts the wait.
     *
     * @param obstacles the laser points not on the map seen now
     * @return true when the person has gone by, or the wait is over: the leg re-plans to its goal
     */
    boolean mayGo(List<Point2> obstacles, double dt) {
        phaseTime += dt;
        boolean someoneThere = obstacles.stream()
                .anyMatch(o -> Math.hypot(o.x() - person.x(), o.y() - person.y()) < PASSED);
        passedFor = someoneThere ? 0 : passedFor + dt;
        if ((phaseTime >= WAIT_MIN && passedFor >= PASSED_FOR) || phaseTime >= WAIT_LIMIT) {
            phase = Phase.NONE;
            return true;
        }
        return false;
    }

    /** Forgets a move aside under way (the leg re-planned for another reason). */
    void cancel() {
        phase = Phase.NONE;
        held = 0;
        clear = 0;
    }
}
