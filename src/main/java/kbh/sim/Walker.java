package kbh.sim;

import kbh.world.PersonSpec;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/**
 * A person walking a scripted route as a kinematic body: seen by the laser, not pushed by the
 * robot. Like people do, they wait while the robot stands right in their way, and after a
 * while turn back along their route, so that neither blocks the other for ever.
 */
final class Walker {
    /** A person stops when the robot's centre is this close ahead of them, within the half-width. */
    private static final double YIELD_DISTANCE = 0.8;
    private static final double YIELD_HALF_WIDTH = 0.6;
    /** Seconds a person waits for the robot before turning back. */
    private static final double YIELD_PATIENCE = 6;
    private final PersonSpec spec;
    private final Body body;
    private final int last;
    private int target = 1;
    private int direction = 1;
    private double waited;
    private boolean done;

    Walker(World world, PersonSpec spec) {
        this.spec = spec;
        BodyDef bd = new BodyDef();
        bd.type = BodyType.KINEMATIC;
        double[] first = spec.route().get(0);
        bd.position.set((float) first[0], (float) first[1]);
        bd.allowSleep = false;
        body = world.createBody(bd);
        CircleShape c = new CircleShape();
        c.m_radius = (float) spec.radius();
        FixtureDef fd = new FixtureDef();
        fd.shape = c;
        body.createFixture(fd);
        last = spec.route().size() - 1;
        done = last < 1;
    }

    /** Sets the velocity for the step that starts at simulated time {@code now}. */
    void prepare(double now, double dt, double robotX, double robotY) {
        if (done || now < spec.startTime()) {
            body.setLinearVelocity(new Vec2(0, 0));
            return;
        }
        Vec2 p = body.getPosition();
        double[] goal = spec.route().get(target);
        double dx = goal[0] - p.x;
        double dy = goal[1] - p.y;
        double d = Math.hypot(dx, dy);
        if (d > 1e-9 && robotInTheWay(p, dx / d, dy / d, robotX, robotY)) {
            body.setLinearVelocity(new Vec2(0, 0));
            waited += dt;
            if (waited >= YIELD_PATIENCE) {
                waited = 0;
                direction = -direction;
                target = advance(target);
            }
            return;
        }
        waited = 0;
        double reach = spec.speed() * dt;
        if (d <= reach) {
            // Land exactly on the waypoint this step, then head for the next one.
            body.setLinearVelocity(new Vec2((float) (dx / dt), (float) (dy / dt)));
            target = advance(target);
        } else {
            body.setLinearVelocity(new Vec2((float) (dx / d * spec.speed()), (float) (dy / d * spec.speed())));
        }
    }

    /** @return the waypoint after {@code i} in the walking direction (wrapping on a loop, turning at the start) */
    private int advance(int i) {
        int n = i + direction;
        if (spec.loop()) {
            return Math.floorMod(n, last + 1);
        }
        if (n > last) {
            done = true;
            return last;
        }
        if (n < 0) {
            direction = 1;
            return Math.min(1, last);
        }
        return n;
    }

    private boolean robotInTheWay(Vec2 p, double ux, double uy, double robotX, double robotY) {
        double rx = robotX - p.x;
        double ry = robotY - p.y;
        double ahead = rx * ux + ry * uy;
        double side = Math.abs(-uy * rx + ux * ry);
        return ahead > 0 && ahead < YIELD_DISTANCE + spec.radius() && side < YIELD_HALF_WIDTH;
    }

    PersonState snapshot() {
        Vec2 p = body.getPosition();
        Vec2 vel = body.getLinearVelocity();
        return new PersonState(spec.name(), p.x, p.y, vel.x, vel.y, spec.radius());
    }
}
