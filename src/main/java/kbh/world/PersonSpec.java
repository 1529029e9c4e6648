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
    public PersonSpec {
        route = route.stream().map(double[]::clone).toList();
    }
}
