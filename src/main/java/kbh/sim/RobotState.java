package kbh.sim;

/**
 * An immutable snapshot of the robot (Player's position2d proxy): pose in metres/radians,
 * measured forward speed v (m/s) and turn rate w (rad/s), at simulated time {@code time} seconds.
 */
public record RobotState(double x, double y, double yaw, double v, double w, double time) {
    /** @return the distance from this pose to (px, py) */
    public double distanceTo(double px, double py) {
        return Math.hypot(px - x, py - y);
    }
}
