package kbh.sim;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import kbh.world.Box;
import kbh.world.PersonSpec;
import kbh.world.RobotStart;
import kbh.world.WorldModel;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyDef;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/**
 * The floor every robot of a world drives on: one JBox2D world with the static walls, a body per robot and the
 * walking people (each a body only while a robot is near it, {@link Walker}), on one fixed-step clock. Each
 * robot's thread asks for the next step through its own {@link SimWorld}; the floor takes it when every robot still
 * on the floor has asked, so a fleet's robots move in lock step and a run is the same every time, whatever order
 * their threads arrive in. A robot whose thread ends {@link #leave}s, and the others step on without it.
 */
public final class SimFloor {
    /** Wall-clock time a robot's thread waits for the others before it looks again whether one of them left. */
    private static final long WAIT_MILLIS = 100;
    /**
     * A walker gets a body when the gap between it and a robot is less than this, plus what both can close in
     * {@link #EMBODY_STEPS} steps: JBox2D then makes their contact before they can touch (it needs the body a step
     * ahead at most).
     */
    private static final double EMBODY_GAP = 0.5;
    private static final int EMBODY_STEPS = 4;
    /** The body goes once the gap is this much wider again, so that a walker at the edge is not made every step. */
    private static final double RELEASE_GAP = 0.5;

    private final WorldModel model;
    private final World world = new World(new Vec2(0, 0));
    private final List<RobotStart> starts;
    private final List<SimWorld> robots = new ArrayList<>();
    private final List<Walker> walkers = new ArrayList<>();
    private final SimMethod method;
    private final List<Runnable> stepObservers = new CopyOnWriteArrayList<>();
    private boolean laserEnabled;
    private volatile long steps;
    private volatile List<PersonState> peopleStates = List.of();
    /** The robots still on the floor, and those of them that asked for the step to come. */
    private final List<SimWorld> present = new ArrayList<>();
    private final java.util.Set<SimWorld> asked = new java.util.LinkedHashSet<>();

    SimFloor(WorldModel model, boolean laserEnabled, List<RobotStart> starts, SimMethod method) {
        this.model = model;
        this.laserEnabled = laserEnabled;
        this.method = method;
        this.starts = List.copyOf(starts);
        // Fixed creation order (file order: walls, robots, people) keeps runs bit-for-bit repeatable.
        Body walls = world.createBody(new BodyDef());
        for (Box b : model.walls()) {
            PolygonShape s = new PolygonShape();
            s.setAsBox((float) (b.width() / 2), (float) (b.height() / 2),
                    new Vec2((float) b.cx(), (float) b.cy()), (float) b.yaw());
            FixtureDef fd = new FixtureDef();
            fd.shape = s;
            fd.friction = 0f;
            walls.createFixture(fd);
        }
        // The robots' bodies come next, each made by its SimWorld (register), then the people.
    }

    /** A robot's SimWorld has made its body; once every robot has, the people are made and everyone senses. */
    void register(SimWorld robot) {
        robots.add(robot);
        if (robots.size() < starts.size()) {
            return;
        }
        present.addAll(robots);
        for (PersonSpec p : model.people()) {
            Walker w = new Walker(p);
            if (method == SimMethod.ALL_BODIES) {
                w.embody(world);
            }
            walkers.add(w);
        }
        publishPeople();
        for (SimWorld r : robots) {
            r.senseAtStart(laserEnabled);
        }
    }

    /**
     * @return one SimWorld per robot of the model ({@link WorldModel#robots()}), in file order, all on one floor
     *     with the laser on
     */
    public static List<SimWorld> fleet(WorldModel model) {
        SimFloor floor = new SimFloor(model, true, model.robots(), SimMethod.FEW_BODIES);
        for (int i = 0; i < model.robots().size(); i++) {
            new SimWorld(floor, i); // registers itself
        }
        return floor.robots();
    }

    /** @return the floor's robots, in file order */
    public List<SimWorld> robots() {
        return List.copyOf(robots);
    }

    int rankOf(SimWorld robot) {
        return robots.indexOf(robot);
    }

    List<SimWorld.OtherRobot> othersThan(SimWorld robot) {
        if (robots.size() == 1) {
            return List.of();
        }
        List<SimWorld.OtherRobot> out = new ArrayList<>(robots.size() - 1);
        for (int i = 0; i < robots.size(); i++) {
            if (robots.get(i) != robot) {
                out.add(new SimWorld.OtherRobot(i, robots.get(i).robotState(), robots.get(i).drivingAtStep()));
            }
        }
        return out;
    }

    SimMethod method() {
        return method;
    }

    List<RobotStart> starts() {
        return starts;
    }

    World world() {
        return world;
    }

    public WorldModel model() {
        return model;
    }

    void setLaserEnabled(boolean on) {
        laserEnabled = on;
    }

    /**
     * Runs after every step, on the thread that took it, while every other robot's thread waits for the step: a
     * scripted panel plays its lines here at the same simulated time in every run.
     */
    public void addStepObserver(Runnable observer) {
        stepObservers.add(observer);
    }

    /** @return simulated seconds since the start, exact multiples of {@link SimWorld#DT} */
    public double time() {
        // Dividing the step count (not summing DT) keeps 3674 steps at exactly 183.7 s.
        return steps / (double) SimWorld.STEPS_PER_SECOND;
    }

    public long steps() {
        return steps;
    }

    List<PersonState> people() {
        return peopleStates;
    }

    /** @return the walkers themselves, for the robots' sensing on the stepping thread */
    List<Walker> walkers() {
        return walkers;
    }

    /** The robot asks for the next step; it returns once the floor took it. */
    void step(SimWorld robot) {
        if (robots.size() == 1) {
            advance(); // a lone robot steps at once, on its own thread, as the simulator always did
            return;
        }
        synchronized (this) {
            if (!present.contains(robot)) {
                present.add(robot); // a robot that left and drives again is back on the floor
            }
            long before = steps;
            asked.add(robot);
            if (asked.containsAll(present)) {
                takeStep();
                return;
            }
            while (steps == before) {
                try {
                    wait(WAIT_MILLIS);
                } catch (InterruptedException e) {
                    asked.remove(robot);
                    Thread.currentThread().interrupt();
                    return;
                }
                if (steps == before && asked.containsAll(present)) {
                    takeStep(); // the robot that was awaited left the floor meanwhile
                }
            }
        }
    }

    /**
     * The robot's thread ended: the other robots step on without it (its body stays where it stands). Nothing
     * waits for a robot that will never ask again.
     */
    public synchronized void leave(SimWorld robot) {
        present.remove(robot);
        asked.remove(robot);
        robot.command(0, 0);
        robot.setDriving(false); // the others see it stand from the next step
        if (!asked.isEmpty() && asked.containsAll(present)) {
            takeStep();
        }
    }

    /** The step, then every waiting robot goes on, even when an observer failed (its thread says why). */
    private void takeStep() {
        try {
            advance();
        } finally {
            asked.clear();
            notifyAll();
        }
    }

    /** One physics step for every robot and walker, then the observers (the thread that took it). */
    private void advance() {
        for (SimWorld r : robots) {
            r.drive();
        }
        double t = (steps + 1) * SimWorld.DT;
        for (Walker p : walkers) {
            Vec2 near = nearestRobot(p);
            p.prepare(t - SimWorld.DT, SimWorld.DT, near.x, near.y);
            if (method == SimMethod.FEW_BODIES) {
                placeInWorld(p, near);
            }
        }
        float h = (float) SimWorld.DT;
        world.step(h, 8, 3);
        for (Walker p : walkers) {
            p.stepped(h);
        }
        steps++;
        publishPeople();
        for (SimWorld r : robots) {
            r.sense(steps, laserEnabled);
        }
        for (Runnable o : stepObservers) {
            o.run();
        }
    }

    /** A walker near the robot becomes a body for the step to come; one well away from it walks on without. */
    private void placeInWorld(Walker p, Vec2 robot) {
        Vec2 at = p.position();
        double gap = Math.hypot(robot.x - at.x, robot.y - at.y) - p.radius() - SimWorld.ROBOT_RADIUS;
        double near = EMBODY_GAP + EMBODY_STEPS * SimWorld.DT * (p.speed() + SimWorld.MAX_SPEED);
        if (gap < near) {
            p.embody(world);
        } else if (gap > near + RELEASE_GAP) {
            p.disembody(world);
        }
    }

    /** The robot a walker yields to: the nearest one (the only one, but in a fleet). */
    private Vec2 nearestRobot(Walker p) {
        Vec2 best = robots.get(0).position();
        if (robots.size() == 1) {
            return best;
        }
        double ax = p.position().x;
        double ay = p.position().y;
        double bestD = Double.POSITIVE_INFINITY;
        for (SimWorld r : robots) {
            Vec2 q = r.position();
            double d = Math.hypot(q.x - ax, q.y - ay);
            if (d < bestD) {
                bestD = d;
                best = q;
            }
        }
        return best;
    }

    private void publishPeople() {
        if (!walkers.isEmpty()) {
            List<PersonState> ps = new ArrayList<>(walkers.size());
            walkers.forEach(wk -> ps.add(wk.snapshot()));
            peopleStates = Collections.unmodifiableList(ps);
        }
    }
}
