package kbh.sim;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.jbox2d.collision.AABB;
import org.jbox2d.collision.RayCastInput;
import org.jbox2d.collision.RayCastOutput;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.World;

/**
 * One robot's 180-beam laser (Stage's sicklaser). Each beam reads the nearest shape it meets, computed by the
 * shape's own JBox2D ray cast, so the ranges are those {@code World.raycast} gave beam by beam; what is cheaper is
 * which shapes a beam asks. The shapes within range (walls, the other robots, every walker, bodied or not) are
 * taken once a scan, nearest first, and each is asked only by the beams that point at it and have not already met
 * something nearer. A beam along a corridor asks one or two walls instead of every wall whose box it crosses.
 */
final class Laser implements Ranger {
    /** Radians added either side of a shape's angular extent: far more than a float beam's error in direction. */
    private static final double ANGLE_MARGIN = 1e-3;
    /** Metres a shape's box may lie beyond a beam's nearest hit and still be asked: far more than float error. */
    private static final double RANGE_MARGIN = 1e-3;
    private static final double STEP = SimWorld.LASER_FOV / (SimWorld.LASER_BEAMS - 1);

    /** A shape within range: where it is, how near its box comes, and the beams that point at it. */
    private static final class Target {
        Shape shape;
        Transform transform;
        double nearest;
        int firstBeam;
        int lastBeam;
    }

    private final Fixture self;
    private final RayCastInput[] beams = new RayCastInput[SimWorld.LASER_BEAMS];
    private final float[] nearestHit = new float[SimWorld.LASER_BEAMS];
    private final RayCastOutput hit = new RayCastOutput();
    private final List<Target> targets = new ArrayList<>();
    private final List<Target> spare = new ArrayList<>();
    private final AABB reach = new AABB();
    /** The box of the shape {@link #consider} looks at. */
    private final AABB box = new AABB();
    private final Vec2 origin = new Vec2();

    /** @param self the robot's own fixture, which its laser does not see */
    Laser(Fixture self) {
        this.self = self;
        for (int i = 0; i < beams.length; i++) {
            beams[i] = new RayCastInput();
        }
    }

    @Override
    public double[] scan(World world, Vec2 from, double yaw, List<Walker> walkers) {
        origin.set(from);
        for (int i = 0; i < beams.length; i++) {
            double a = yaw - SimWorld.LASER_FOV / 2 + i * STEP;
            beams[i].p1.set(origin);
            beams[i].p2.set((float) (origin.x + SimWorld.LASER_RANGE * Math.cos(a)),
                    (float) (origin.y + SimWorld.LASER_RANGE * Math.sin(a)));
            beams[i].maxFraction = 1f;
            nearestHit[i] = 1f;
        }
        gatherTargets(world, yaw, walkers);
        for (Target t : targets) {
            for (int i = t.firstBeam; i <= t.lastBeam; i++) {
                if (nearestHit[i] * SimWorld.LASER_RANGE + RANGE_MARGIN < t.nearest) {
                    continue;
                }
                if (t.shape.raycast(hit, beams[i], t.transform, 0) && hit.fraction < nearestHit[i]) {
                    nearestHit[i] = hit.fraction;
                }
            }
        }
        double[] ranges = new double[beams.length];
        for (int i = 0; i < ranges.length; i++) {
            ranges[i] = nearestHit[i] * SimWorld.LASER_RANGE;
        }
        return ranges;
    }

    /** The shapes within range that some beam points at, nearest box first. */
    private void gatherTargets(World world, double yaw, List<Walker> walkers) {
        spare.addAll(targets);
        targets.clear();
        float r = (float) (SimWorld.LASER_RANGE + RANGE_MARGIN);
        reach.lowerBound.set(origin.x - r, origin.y - r);
        reach.upperBound.set(origin.x + r, origin.y + r);
        world.queryAABB(f -> {
            // Walkers are asked below, bodied or not, so that a walker is seen the same either way.
            if (f != self && !(f.getBody().getUserData() instanceof Walker)) {
                consider(f.getShape(), f.getBody().getTransform(), yaw);
            }
            return true;
        }, reach);
        for (Walker w : walkers) {
            consider(w.shape(), w.transform(), yaw);
        }
        targets.sort(Comparator.comparingDouble(t -> t.nearest));
    }

    /** Adds the shape placed by {@code transform} when its box is within range and in the field of view. */
    private void consider(Shape shape, Transform transform, double yaw) {
        shape.computeAABB(box, transform, 0);
        double dx = Math.max(0, Math.max(box.lowerBound.x - origin.x, origin.x - box.upperBound.x));
        double dy = Math.max(0, Math.max(box.lowerBound.y - origin.y, origin.y - box.upperBound.y));
        double nearest = Math.hypot(dx, dy);
        if (nearest > SimWorld.LASER_RANGE) {
            return;
        }
        int first = 0;
        int last = SimWorld.LASER_BEAMS - 1;
        if (nearest > 0) {
            // Seen from outside its box, the shape lies within the angles of the box's corners.
            double cx = (box.lowerBound.x + box.upperBound.x) / 2.0;
            double cy = (box.lowerBound.y + box.upperBound.y) / 2.0;
            double centre = Math.atan2(cy - origin.y, cx - origin.x);
            double half = 0;
            for (int k = 0; k < 4; k++) {
                double x = (k & 1) == 0 ? box.lowerBound.x : box.upperBound.x;
                double y = (k & 2) == 0 ? box.lowerBound.y : box.upperBound.y;
                half = Math.max(half, Math.abs(wrap(Math.atan2(y - origin.y, x - origin.x) - centre)));
            }
            if (half < Math.PI / 2) {
                int[] range = beamsWithin(wrap(centre - yaw), half + ANGLE_MARGIN);
                if (range == null) {
                    return;
                }
                first = range[0];
                last = range[1];
            }
        }
        Target t = spare.isEmpty() ? new Target() : spare.remove(spare.size() - 1);
        t.shape = shape;
        t.transform = transform;
        t.nearest = nearest;
        t.firstBeam = first;
        t.lastBeam = last;
        targets.add(t);
    }

    /**
     * @param centre the extent's middle, relative to the heading, radians in [-pi, pi]
     * @param half half the extent's width, less than pi/2 plus the margin
     * @return the first and last beam pointing within the extent, or null when none does
     */
    private static int[] beamsWithin(double centre, double half) {
        int first = SimWorld.LASER_BEAMS;
        int last = -1;
        // The extent may reach past +-pi: the beams there are its copy a turn round.
        for (int turn = -1; turn <= 1; turn++) {
            double lo = centre + turn * 2 * Math.PI - half + SimWorld.LASER_FOV / 2;
            double hi = centre + turn * 2 * Math.PI + half + SimWorld.LASER_FOV / 2;
            int i0 = Math.max(0, (int) Math.ceil(lo / STEP));
            int i1 = Math.min(SimWorld.LASER_BEAMS - 1, (int) Math.floor(hi / STEP));
            if (i0 <= i1) {
                first = Math.min(first, i0);
                last = Math.max(last, i1);
            }
        }
        return last < 0 ? null : new int[] {first, last};
    }

    /** @return the angle a turned into [-pi, pi) */
    private static double wrap(double a) {
        return a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
    }
}
