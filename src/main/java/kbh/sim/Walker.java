package kbh.sim;

import kbh.world.PersonSpec;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/**
 * A person walking a scripted route: seen by the laser, not pushed by the robot. Like people do, they wait while
 * the robot stands right in their way, and after a while turn back along their route, so that neither blocks the
 * other for ever.
 *
 * <p>The walker is a circle of its own, out of JBox2D's broadphase, and becomes a kinematic body only while a robot
 * is near ({@link #embody}): then JBox2D blocks and pushes the robot and reports the contact exactly as it did when
 * every walker was a body. Walkers never collide with each other or the walls, so keeping them all in the
 * broadphase cost pair updates that decided nothing. Out of the world the walker moves by the same float sum
 * JBox2D's island solver makes for a kinematic body ({@code c += h * v}), so its path is the same to the bit
 * whether it had a body or not.
 */
final class Walker {
    /** A person stops when the robot's centre is this close ahead of them, within the half-width. */
    private static final double YIELD_DISTANCE = 0.8;
    private static final double YIELD_HALF_WIDTH = 0.6;
    /** Seconds a person waits for the robot before turning back. */
    private static final double YIELD_PATIENCE = 6;
    private final PersonSpec spec;
    private final CircleShape shape = new CircleShape();
    /**
     * Where the walker is, as JBox2D's shape queries take a place: its centre (the float sweep centre of its body)
     * and no turn, as its body never turns.
     */
    private final Transform transform = new Transform();
    private final Vec2 position = transform.p;
    /** The velocity of the step to come. */
    private final Vec2 velocity = new Vec2();
    private Body body;
    private final int last;
    private int target = 1;
    private int direction = 1;
    private double waited;
    private boolean done;

    Walker(PersonSpec spec) {
        this.spec = spec;
        double[] first = spec.route().get(0);
        position.set((float) first[0], (float) first[1]);
        shape.m_radius = (float) spec.radius();
        last = spec.route().size() - 1;
        done = last < 1;
    }

    /** Sets the velocity for the step that starts at simulated time {@code now}. */
    void prepare(double now, double dt, double robotX, double robotY) {
        if (done || now < spec.startTime()) {
            setVelocity(0, 0);
            return;
        }
        Vec2 p = position;
        double[] goal = spec.route().get(target);
        double dx = goal[0] - p.x;
        double dy = goal[1] - p.y;
        double d = Math.hypot(dx, dy);
        if (d > 1e-9 && robotInTheWay(p, dx / d, dy / d, robotX, robotY)) {
            setVelocity(0, 0);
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
            setVelocity((float) (dx / dt), (float) (dy / dt));
            target = advance(target);
        } else {
            setVelocity((float) (dx / d * spec.speed()), (float) (dy / d * spec.speed()));
        }
    }

    private void setVelocity(float vx, float vy) {
        velocity.set(vx, vy);
        if (body != null) {
            body.setLinearVelocity(velocity);
        }
    }

    /** The physics step of length {@code h} has been taken: a body moved with JBox2D, a free walker moves here. */
    void stepped(float h) {
        if (body != null) {
            // JBox2D may have moved it back to a time of impact with a robot: its body is the truth.
            position.set(body.getPosition());
            velocity.set(body.getLinearVelocity());
        } else {
            position.x += h * velocity.x;
            position.y += h * velocity.y;
        }
    }

    /** Gives the walker a kinematic body where it stands, moving at its velocity (no-op when it has one). */
    void embody(World world) {
        if (body != null) {
            return;
        }
        BodyDef bd = new BodyDef();
        bd.type = BodyType.KINEMATIC;
        bd.position.set(position);
        bd.linearVelocity.set(velocity);
        bd.allowSleep = false;
        bd.userData = this;
        body = world.createBody(bd);
        FixtureDef fd = new FixtureDef();
        fd.shape = shape;
        body.createFixture(fd);
    }

    /** Takes the walker's body out of the world (no-op when it has none); it walks on out of the broadphase. */
    void disembody(World world) {
        if (body != null) {
            world.destroyBody(body);
            body = null;
        }
    }

    boolean embodied() {
        return body != null;
    }

    /** @return the walker's centre, the live vector: read it, do not keep it */
    Vec2 position() {
        return position;
    }

    /** @return where the walker's {@link #shape()} is, for JBox2D's ray casts and distances: read it, do not keep it */
    Transform transform() {
        return transform;
    }

    /** @return the walker's circle, centred on its origin (place it with {@link #transform()}) */
    CircleShape shape() {
        return shape;
    }

    double radius() {
        return spec.radius();
    }

    double speed() {
        return spec.speed();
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
        return new PersonState(spec.name(), position.x, position.y, velocity.x, velocity.y, spec.radius());
    }
}
