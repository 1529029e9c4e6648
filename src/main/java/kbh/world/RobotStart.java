package kbh.world;

/** The robot's start pose and footprint (Stage's {@code pioneer2dx}/{@code position} entity), yaw in radians. */
public record RobotStart(String name, double x, double y, double yaw, double length, double width) {
}
