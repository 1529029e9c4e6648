package kbh.setting;

import kbh.world.Place;
import kbh.world.RobotStart;
import kbh.world.WorldModel;

/**
 * Where the robot starts and returns when the setting contract's start_point/2
 * says in_front_of: the Policy-Base names the start location (the hospital's
 * robot_start_location/1, e.g. nursesRoom) and the world puts the robot in
 * front of it (thesis 5.3.4: "it returns to the start location
 * i.e., in front of Nurses Room"), so the start point is the robot's start
 * pose, labelled after that location. Where it says at (the office's secretary's desk), the start point is the
 * place itself, or, for a robot of a fleet parked beside it (another robot stands at it), that robot's start pose,
 * labelled "beside" the place.
 */
final class StartPoint {
    /** How far the robot's start pose may lie from the named location to count as "in front of" it, metres. */
    static final double IN_FRONT_OF = 8.0;
    /** How far it may lie to the side of the place's facing line (a door's half width or so), metres. */
    static final double BESIDE = 1.5;

    private StartPoint() {
    }

    /**
     * @param named the Policy-Base's start location, a place of the world
     * @return the robot's start pose, labelled "in front of" the place, when the world puts the robot there; else
     *     the place itself
     */
    static Place inFrontOf(Place named, WorldModel world) {
        RobotStart robot = world.robot();
        double dx = robot.x() - named.x();
        double dy = robot.y() - named.y();
        // In front of a room: near it and on the line it faces, not merely near (the next door is 6.7 m away).
        double aside = Math.abs(Math.cos(named.yaw()) * dy - Math.sin(named.yaw()) * dx);
        if (Math.hypot(dx, dy) > IN_FRONT_OF || aside > BESIDE) {
            return named;
        }
        return new Place(named.name(), named.id(), "in front of " + named.label(), robot.x(), robot.y(), robot.yaw());
    }

    /**
     * @param named the Policy-Base's start place, where the robot starts (the office's desk)
     * @return the place; or the robot's start pose labelled "beside" it when the world parks the robot within
     *     {@link #BESIDE} of it but not on it (a fleet's second robot at the secretary's desk)
     */
    static Place at(Place named, WorldModel world) {
        RobotStart robot = world.robot();
        double d = Math.hypot(robot.x() - named.x(), robot.y() - named.y());
        if (d < 1e-6 || d > BESIDE) {
            return named;
        }
        return new Place(named.name(), named.id(), "beside " + named.label(), robot.x(), robot.y(), robot.yaw());
    }
}
