package kbh.world;

/** A point on the floor in metres (trajectories, waypoints, event markers). */
public record Point2(double x, double y) {
}
