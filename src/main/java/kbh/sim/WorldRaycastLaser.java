package kbh.sim;

import java.util.List;
import org.jbox2d.callbacks.RayCastCallback;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.World;

/**
 * The laser as it was before issue 28 ({@link SimMethod#ALL_BODIES}): one {@code World.raycast} a beam through
 * JBox2D's broadphase, which then holds every walker. It sees only what has a body.
 */
final class WorldRaycastLaser implements Ranger {
    private static final double STEP = SimWorld.LASER_FOV / (SimWorld.LASER_BEAMS - 1);
    private final NearestHit nearestHit;

    /** @param self the robot's own fixture, which its laser does not see */
    WorldRaycastLaser(Fixture self) {
        nearestHit = new NearestHit(self);
    }

    @Override
    public double[] scan(World world, Vec2 from, double yaw, List<Walker> walkers) {
        double[] ranges = new double[SimWorld.LASER_BEAMS];
        Vec2 p = new Vec2(from);
        Vec2 to = new Vec2();
        for (int i = 0; i < ranges.length; i++) {
            double a = yaw - SimWorld.LASER_FOV / 2 + i * STEP;
            to.set((float) (p.x + SimWorld.LASER_RANGE * Math.cos(a)),
                    (float) (p.y + SimWorld.LASER_RANGE * Math.sin(a)));
            nearestHit.fraction = 1f;
            world.raycast(nearestHit, p, to);
            ranges[i] = nearestHit.fraction * SimWorld.LASER_RANGE;
        }
        return ranges;
    }

    /** Keeps the nearest hit: returning the fraction clips the ray there. */
    private static final class NearestHit implements RayCastCallback {
        private final Fixture self;
        float fraction;

        NearestHit(Fixture self) {
            this.self = self;
        }

        @Override
        public float reportFixture(Fixture fixture, Vec2 point, Vec2 normal, float f) {
            if (fixture == self) {
                return -1f;
            }
            fraction = Math.min(fraction, f);
            return f;
        }
    }
}
