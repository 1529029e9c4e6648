package kbh.sim;

import java.util.ArrayList;
import java.util.List;
import kbh.world.RobotStart;
import kbh.world.WorldModel;
import org.jbox2d.collision.AABB;
import org.jbox2d.collision.Distance;
import org.jbox2d.collision.DistanceInput;
import org.jbox2d.collision.DistanceOutput;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.common.Transform;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.Fixture;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.contacts.ContactEdge;

/**
 * The simulator that replaces the thesis's Player/Stage, as one robot drives it: a top-down JBox2D world
 * ({@link SimFloor}) with static walls, walking people and this differential-drive robot with its 180-beam laser,
 * on the floor's fixed-step clock. A fleet's robots share one floor, each with a SimWorld of its own
 * ({@link SimFloor#fleet}); every other robot is a body on its laser. Not thread-safe: exactly one thread per
 * robot calls {@link #step()}; other threads may call {@link #command}, {@link #setEmergencyStop} and read the
 * immutable snapshots.
 */
public final class SimWorld {
    /** Steps per simulated second; the clock counts steps so that times are exact. */
    public static final int STEPS_PER_SECOND = 20;
    /** Fixed physics step, seconds. */
    public static final double DT = 1.0 / STEPS_PER_SECOND;
    public static final double ROBOT_RADIUS = 0.25;
    /** Stage pioneer_base velocity_bounds / acceleration_bounds. */
    public static final double MAX_SPEED = 0.5;
    public static final double MAX_TURN_RATE = Math.toRadians(90);
    public static final double MAX_ACCEL = 0.5;
    public static final double MAX_TURN_ACCEL = Math.toRadians(90);
    public static final int LASER_BEAMS = 180;
    public static final double LASER_FOV = Math.PI;
    public static final double LASER_RANGE = 8.0;
    /** Steps between laser scans: 10 Hz. */
    public static final int LASER_EVERY = 2;
    /** Radius around the robot searched for the closest wall or person. */
    private static final double CLEARANCE_SEARCH = 1.5;

    private record Command(double v, double w) {
    }

    private final SimFloor floor;
    private final RobotStart start;
    private final Body robot;
    private final Fixture robotFixture;
    private volatile Command command = new Command(0, 0);
    private volatile boolean emergencyStop;
    private volatile boolean driving;
    /** Driving as of the last step, taken on the stepping thread (the fleet's others read this one). */
    private volatile boolean drivingAtStep;
    private double v;
    private double w;
    private volatile RobotState state;
    private volatile LaserScan scan;
    private volatile boolean contact;
    private double closestWall = Double.POSITIVE_INFINITY;
    private double closestPerson = Double.POSITIVE_INFINITY;
    private final Ranger laser;

    /** Builds the world of one robot (the model's first) with the laser on. */
    public SimWorld(WorldModel model) {
        this(model, true);
    }

    public SimWorld(WorldModel model, boolean laserEnabled) {
        this(model, laserEnabled, SimMethod.FEW_BODIES);
    }

    /** @param method how the floor finds contacts and laser hits: the run is the same either way, its cost not */
    public SimWorld(WorldModel model, boolean laserEnabled, SimMethod method) {
        this(new SimFloor(model, laserEnabled, List.of(model.robot()), method), 0);
    }

    /** The robot of a floor's fleet, made in file order: it makes its body and registers with the floor. */
    SimWorld(SimFloor floor, int index) {
        this.floor = floor;
        this.start = floor.starts().get(index);
        BodyDef bd = new BodyDef();
        bd.type = BodyType.DYNAMIC;
        bd.position.set((float) start.x(), (float) start.y());
        bd.angle = (float) start.yaw();
        bd.allowSleep = false;
        robot = floor.world().createBody(bd);
        CircleShape c = new CircleShape();
        c.m_radius = (float) ROBOT_RADIUS;
        FixtureDef fd = new FixtureDef();
        fd.shape = c;
        fd.density = 117f; // about Stage's 23 kg pioneer
        fd.friction = 0f;
        robotFixture = robot.createFixture(fd);
        laser = floor.method() == SimMethod.ALL_BODIES ? new WorldRaycastLaser(robotFixture)
                : new Laser(robotFixture);
        floor.register(this);
    }

    /** @return the floor this robot drives on, with the other robots of its fleet */
    public SimFloor floor() {
        return floor;
    }

    /**
     * Another robot of the floor as this one sees it.
     *
     * @param rank its place in the world file's order (0 first): the first has the right of way
     * @param state its pose and speed after the last step
     * @param driving whether it drives a leg now (else it stands: at a place, at its start, braked)
     */
    public record OtherRobot(int rank, RobotState state, boolean driving) {
    }

    /** The Controller's leg says it drives (thread-safe): the fleet's other robots see it. */
    public void setDriving(boolean on) {
        driving = on;
    }

    /** @return whether it drove a leg at the last step: what the others see, the same whatever thread reads it */
    boolean drivingAtStep() {
        return drivingAtStep;
    }


    /** @return this robot's place in the world file's order, 0 first */
    public int rank() {
        return floor.rankOf(this);
    }

    /** @return every other robot of the floor (none for a lone robot) */
    public List<OtherRobot> otherRobots() {
        return floor.othersThan(this);
    }

    /** @return the robot's name and start pose in the world file */
    public RobotStart start() {
        return start;
    }

    public WorldModel model() {
        return floor.model();
    }

    /**
     * Sets the velocity the robot should drive at (thread-safe); clipped to the drive's limits
     * and reached under its acceleration limits, from the next step.
     */
    public void command(double speed, double turnRate) {
        command = new Command(speed, turnRate);
    }

    /** Engages or releases the emergency brake (thread-safe): while engaged the robot stands still from the next step. */
    public void setEmergencyStop(boolean on) {
        emergencyStop = on;
    }

    public boolean isEmergencyStopped() {
        return emergencyStop;
    }

    public void setLaserEnabled(boolean on) {
        floor.setLaserEnabled(on);
    }

    /**
     * Advances the world by {@link #DT}: at once for a lone robot; for a fleet's, once every robot of the floor has
     * asked for the step (each robot's thread waits for the others), so all robots share one clock.
     */
    public void step() {
        floor.step(this);
    }

    /** Sets the body's velocity for the step to come from the command (the floor's stepping thread). */
    void drive() {
        Command cmd = command;
        double yaw = robot.getAngle();
        if (emergencyStop) {
            // The brake bypasses the acceleration limit: it must hold from this very step.
            v = 0;
            w = 0;
        } else {
            v = approach(v, clamp(cmd.v, MAX_SPEED), MAX_ACCEL * DT);
            w = approach(w, clamp(cmd.w, MAX_TURN_RATE), MAX_TURN_ACCEL * DT);
        }
        // Exact unicycle arc over one step, expressed as the constant velocity that covers it.
        double dx;
        double dy;
        if (Math.abs(w) < 1e-9) {
            dx = v * DT * Math.cos(yaw);
            dy = v * DT * Math.sin(yaw);
        } else {
            dx = v / w * (Math.sin(yaw + w * DT) - Math.sin(yaw));
            dy = v / w * (Math.cos(yaw) - Math.cos(yaw + w * DT));
        }
        robot.setLinearVelocity(new Vec2((float) (dx / DT), (float) (dy / DT)));
        robot.setAngularVelocity((float) w);
    }

    /** @return where the robot's body is now (the floor's stepping thread) */
    Vec2 position() {
        return robot.getPosition();
    }

    /** After the physics step: contact, pose, and at the laser's rate the scan and clearance (stepping thread). */
    void sense(long steps, boolean laserEnabled) {
        drivingAtStep = driving && !emergencyStop;
        contact = touching();
        publish();
        if (steps % LASER_EVERY == 0) {
            if (laserEnabled) {
                scan();
            }
            measureClearance();
        }
    }

    /** The first pose and scan, before any step. */
    void senseAtStart(boolean laserEnabled) {
        publish();
        if (laserEnabled) {
            scan();
        }
    }

    /** @return simulated seconds since the start, exact multiples of {@link #DT} */
    public double time() {
        return floor.time();
    }

    public long steps() {
        return floor.steps();
    }

    public RobotState robotState() {
        return state;
    }

    /** @return the latest scan (10 Hz), or null when the laser is off */
    public LaserScan laserScan() {
        return scan;
    }

    public List<PersonState> people() {
        return floor.people();
    }

    /** @return whether the robot touches a wall, a person or another robot after the last step (stall detection) */
    public boolean inContact() {
        return contact;
    }

    /** @return the smallest gap seen so far between the robot's body and a wall or person, metres */
    public double closestApproach() {
        return Math.min(closestWall, closestPerson);
    }

    public double closestWall() {
        return closestWall;
    }

    public double closestPerson() {
        return closestPerson;
    }

    /** Starts a new closest-approach measurement (e.g. per navigation leg). */
    public void resetClosestApproach() {
        // A fleet's robots begin legs on their own threads between two steps: JBox2D's queries share state, so
        // one robot queries the world at a time (a lone robot's floor is never contended).
        synchronized (floor) {
            closestWall = Double.POSITIVE_INFINITY;
            closestPerson = Double.POSITIVE_INFINITY;
            measureClearance();
        }
    }

    private void publish() {
        Vec2 p = robot.getPosition();
        Vec2 lv = robot.getLinearVelocity();
        double yaw = robot.getAngle();
        double forward = lv.x * Math.cos(yaw) + lv.y * Math.sin(yaw);
        state = new RobotState(p.x, p.y, yaw, forward, robot.getAngularVelocity(), time());
    }

    private boolean touching() {
        for (ContactEdge e = robot.getContactList(); e != null; e = e.next) {
            if (e.contact.isTouching()) {
                return true;
            }
        }
        return false;
    }

    private void scan() {
        Vec2 p = robot.getPosition();
        double yaw = robot.getAngle();
        double[] ranges = laser.scan(floor.world(), p, yaw, floor.walkers());
        scan = new LaserScan(time(), p.x, p.y, yaw, -LASER_FOV / 2, LASER_FOV / (LASER_BEAMS - 1), LASER_RANGE,
                ranges);
    }

    private final DistanceInput distIn = new DistanceInput();
    private final DistanceOutput distOut = new DistanceOutput();
    private final Distance distance = new Distance();

    private void measureClearance() {
        Vec2 p = robot.getPosition();
        float r = (float) CLEARANCE_SEARCH;
        AABB box = new AABB(new Vec2(p.x - r, p.y - r), new Vec2(p.x + r, p.y + r));
        List<Fixture> near = new ArrayList<>();
        floor.world().queryAABB(f -> {
            // Walkers are measured below, bodied or not, so that a walker's gap is the same either way.
            if (f != robotFixture && !(f.getBody().getUserData() instanceof Walker)) {
                near.add(f);
            }
            return true;
        }, box);
        for (Fixture f : near) {
            double d = gap(f.getShape(), f.getBody().getTransform());
            // Another robot of the fleet is someone to keep clear of; the walls are static.
            if (f.getBody().getType() != BodyType.STATIC) {
                closestPerson = Math.min(closestPerson, d);
            } else {
                closestWall = Math.min(closestWall, d);
            }
        }
        AABB walker = new AABB();
        for (Walker w : floor.walkers()) {
            w.shape().computeAABB(walker, w.transform(), 0);
            if (AABB.testOverlap(walker, box)) {
                closestPerson = Math.min(closestPerson, gap(w.shape(), w.transform()));
            }
        }
    }

    /** @return the gap between the robot's body and the shape, by JBox2D's distance (GJK), metres */
    private double gap(Shape shape, Transform transform) {
        distIn.proxyA.set(robotFixture.getShape(), 0);
        distIn.proxyB.set(shape, 0);
        distIn.transformA.set(robot.getTransform());
        distIn.transformB.set(transform);
        distIn.useRadii = true;
        Distance.SimplexCache cache = new Distance.SimplexCache();
        distance.distance(distOut, cache, distIn);
        return distOut.distance;
    }

    private static double clamp(double x, double limit) {
        return Math.max(-limit, Math.min(limit, x));
    }

    private static double approach(double current, double target, double maxChange) {
        if (target > current) {
            return Math.min(target, current + maxChange);
        }
        return Math.max(target, current - maxChange);
    }
}
