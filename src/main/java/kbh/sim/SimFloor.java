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
 * The floor every robot of a world drives on: one JBox2D world with the static walls, the walking people and a
 * body per robot, on one fixed-step clock. Each robot's thread asks for the next step through its own
 * {@link SimWorld}; the floor takes it when every robot still on the floor has asked, so a fleet's robots move in
 * lock step and a run is the same every time, whatever order their threads arrive in. A robot whose thread ends
 * {@link #leave}s, and the others step on without it.
 */
public final class SimFloor {
    /** Wall-clock time a robot's thread waits for the others before it looks again whether one of them left. */
    private static final long WAIT_MILLIS = 100;

    private final WorldModel model;
    private final World world = new World(new Vec2(0, 0));
    private final List<RobotStart> starts;
    private final List<SimWorld> robots = new ArrayList<>();
    private final List<Walker> walkers = new ArrayList<>();
    private final List<Runnable> stepObservers = new CopyOnWriteArrayList<>();
    private boolean laserEnabled;
    private volatile long steps;
    private volatile List<PersonState> peopleStates = List.of();
    /** The robots still on the floor, and those of them that asked for the step to come. */
    private final List<SimWorld> present = new ArrayList<>();
    private final java.util.Set<SimWorld> asked = new java.util.LinkedHashSet<>();

    SimFloor(WorldModel model, boolean laserEnabled, List<RobotStart> starts) {
        this.model = model;
        this.laserEnabled = laserEnabled;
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
            walkers.add(new Walker(world, p));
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
        SimFloor floor = new SimFloor(model, true, model.robots());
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
        }
        world.step((float) SimWorld.DT, 8, 3);
        steps++;
        publishPeople();
        for (SimWorld r : robots) {
            r.sense(steps, laserEnabled);
        }
        for (Runnable o : stepObservers) {
            o.run();
        }
    }

    /** The robot a walker yields to: the nearest one (the only one, but in a fleet). */
    private Vec2 nearestRobot(Walker p) {
        Vec2 best = robots.get(0).position();
        if (robots.size() == 1) {
            return best;
        }
        PersonState at = p.snapshot();
        double bestD = Double.POSITIVE_INFINITY;
        for (SimWorld r : robots) {
            Vec2 q = r.position();
            double d = Math.hypot(q.x - at.x(), q.y - at.y());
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
