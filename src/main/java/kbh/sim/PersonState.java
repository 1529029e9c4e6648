package kbh.sim;

/** An immutable snapshot of one walking person (a dynamic obstacle), position in metres and velocity in m/s. */
public record PersonState(String name, double x, double y, double vx, double vy, double radius) {
}
