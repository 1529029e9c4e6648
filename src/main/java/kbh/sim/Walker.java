package kbh.sim;

import kbh.world.PersonSpec;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/** A person walking a scripted route as a kinematic body: seen by the laser, not pushed by the robot. */
final class Walker {
    private final PersonSpec spec;
    private final Body body;
    private int target = 1;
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
        done = spec.route().size() < 2;
    }

    /** Sets the velocity for the step that starts at simulated time {@code now}. */
    void prepare(double now, double dt) {
        if (done || now < spec.startTime()) {
            body.setLinearVelocity(new Vec2(0, 0));
            return;
        }
        Vec2 p = body.getPosition();
        double[] goal = spec.route().get(target);
        double dx = goal[0] - p.x;
        double dy = goal[1] - p.y;
        double d = Math.hypot(dx, dy);
        double reach = spec.speed() * dt;
        if (d <= reach) {
            // Land exactly on the waypoint this step, then head for the next one.
            body.setLinearVelocity(new Vec2((float) (dx / dt), (float) (dy / dt)));
            target++;
            if (target >= spec.route().size()) {
                if (spec.loop()) {
                    target = 0;
                } else {
                    done = true;
                }
            }
        } else {
            body.setLinearVelocity(new Vec2((float) (dx / d * spec.speed()), (float) (dy / d * spec.speed())));
        }
    }

    PersonState snapshot() {
        Vec2 p = body.getPosition();
        Vec2 vel = body.getLinearVelocity();
        return new PersonState(spec.name(), p.x, p.y, vel.x, vel.y, spec.radius());
    }
}
