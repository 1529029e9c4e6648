package kbh.world;

import java.util.List;

/**
 * A person who walks a fixed route (a dynamic obstacle for the robot's emergency brake and
 * obstacle stop); from the world file's {@code person ( ... )} entity.
 *
 * @param route     waypoints x0,y0,x1,y1,... in metres; the person stands at the first until {@code startTime}
 * @param loop      walk the route again and again (last point back to the first) instead of stopping at the end
 * @param startTime simulated seconds before the person starts walking
 */
public record PersonSpec(String name, double speed, List<double[]> route, boolean loop, double startTime, double radius) {
    /** The fastest a person walks, in m/s: a runner; anything faster is a mistake in the file. */
    public static final double MAX_SPEED = 5;
    /** How far from the origin a route may go, in metres: NaN or 1e300 would spin the physics for ever. */
    public static final double MAX_EXTENT = 100_000;

    /** @throws IllegalArgumentException naming the first value that is not finite or not in its range */
    public PersonSpec {
        if (!(speed > 0 && speed <= MAX_SPEED)) {
            throw new IllegalArgumentException("person " + name + ": speed must be more than 0 and at most " + MAX_SPEED
                    + " m/s, not " + speed);
        }
        if (!(radius > 0 && radius <= 5)) {
            throw new IllegalArgumentException("person " + name + ": radius must be more than 0 and at most 5 m, not "
                    + radius);
        }
        if (!(startTime >= 0 && startTime <= 1e7)) {
            throw new IllegalArgumentException("person " + name + ": start time must be from 0 to 10,000,000 s, not "
                    + startTime);
        }
        for (double[] p : route) {
            if (p.length != 2 || !(Math.abs(p[0]) <= MAX_EXTENT) || !(Math.abs(p[1]) <= MAX_EXTENT)) {
                throw new IllegalArgumentException("person " + name + ": route point " + java.util.Arrays.toString(p)
                        + " is not a finite position within " + (long) MAX_EXTENT + " m of the origin");
            }
        }
        route = route.stream().map(double[]::clone).toList();
    }
}
