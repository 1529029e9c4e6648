package kbh.controller;

import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import kbh.sim.RobotState;
import kbh.sim.SimWorld;
import kbh.world.Place;
import kbh.world.Point2;

/**
 * The thesis's Controller layer: moves the robot to a place (global A* path, local
 * go-to-waypoint control with a laser obstacle stop), localizes it on arrival, detects stalls
 * and unreachable goals, and honours the emergency brake. A {@link Leg} is ticked one physics step at a
 * time by whoever owns the robot controller thread; {@link #goTo} ticks one to its end, stepping the
 * {@link SimWorld} on the calling thread; {@link #emergencyStop},
 * {@link #release} and {@link #abort} may be called from any thread.
 */
public final class Controller {
    /** Grid resolution of the planning map, metres. */
    public static final double GRID_RESOLUTION = 0.1;
    /** Simulated seconds a leg may take (brake time not counted). */
    public static final double LEG_TIME_LIMIT = 600;
    private final SimWorld sim;
    private final PathPlanner planner;
    private final List<StepObserver> observers = new CopyOnWriteArrayList<>();
    private volatile boolean abortRequested;
    private volatile double realTimeFactor;
    /** The waypoints of the leg under way, as the leg follows them, and the first not yet passed. */
    private record Route(List<Point2> points, int next) {
    }

    private static final Route NO_ROUTE = new Route(List.of(), 0);
    /** Replaced whole, so that a reader on another thread sees points and index that belong together. */
    private volatile Route route = NO_ROUTE;

    public Controller(SimWorld sim) {
        this.sim = sim;
        this.planner = new PathPlanner(new OccupancyGrid(sim.model(), GRID_RESOLUTION));
    }

    public SimWorld sim() {
        return sim;
    }

    public PathPlanner planner() {
        return planner;
    }

    public void addStepObserver(StepObserver o) {
        observers.add(o);
    }

    public void removeStepObserver(StepObserver o) {
        observers.remove(o);
    }

    /** Engages the emergency brake (thread-safe): zero velocity from the next step until {@link #release()}. */
    public void emergencyStop() {
        sim.setEmergencyStop(true);
    }

    /** Releases the emergency brake (thread-safe); a running goTo drives on. */
    public void release() {
        sim.setEmergencyStop(false);
    }

    public boolean isEmergencyStopped() {
        return sim.isEmergencyStopped();
    }

    /** Cancels the running leg at its next step (thread-safe); if no leg runs, the next one returns ABORTED at once. */
    public void abort() {
        abortRequested = true;
    }

    /**
     * @param factor simulated seconds per wall-clock second; 0 runs as fast as possible. Pacing
     *               only sleeps between steps and never changes the simulated results.
     */
    public void setRealTimeFactor(double factor) {
        realTimeFactor = Math.max(0, factor);
    }

    /** @return the planned waypoints from the robot's pose to (x, y), or empty when unreachable */
    public Optional<List<Point2>> plan(double x, double y) {
        RobotState s = sim.robotState();
        return planner.plan(s.x(), s.y(), x, y);
    }

    public NavResult goTo(Place target) {
        return goTo(target.x(), target.y(), target.describe());
    }

    public NavResult goTo(double x, double y) {
        return goTo(x, y, String.format(Locale.ROOT, "(%.2f, %.2f)", x, y));
    }

    /** Drives to (x, y), blocking until arrived, blocked, unreachable or aborted: the leg ticked to its end. */
    public NavResult goTo(double x, double y, String goalName) {
        Leg leg = leg(x, y, goalName);
        NavResult r = leg.begin();
        while (r == null) {
            r = leg.tick();
            if (r == null) {
                leg.step();
            }
        }
        return r;
    }

    /** @return a leg to the place, not begun: whoever owns the robot controller thread ticks it */
    public Leg leg(Place target) {
        return leg(target.x(), target.y(), target.describe());
    }

    private Leg leg(double x, double y, String goalName) {
        return new Leg(this, x, y, goalName);
    }

    /** The leg under way has ended: no route is shown. */
    void clearRoute() {
        route = NO_ROUTE;
    }

    /**
     * @return the path the robot still follows (the leg's own waypoints not yet passed, re-planned as it
     *     re-plans), or empty
     */
    public List<Point2> route() {
        Route r = route;
        return r.points().subList(Math.min(r.next(), r.points().size()), r.points().size());
    }

    /** Called by the leg each time it sets its waypoints (robot controller thread). */
    void showRoute(List<Point2> waypoints) {
        route = new Route(List.copyOf(waypoints), 0);
    }

    /** Called by the leg when it has passed the waypoints before this one (robot controller thread). */
    void showRouteFrom(int next) {
        route = new Route(route.points(), next);
    }

    /** Forgets an {@link #abort()} that came after the leg it was meant for had ended. */
    public void clearAbort() {
        abortRequested = false;
    }

    /** @return true once after {@link #abort()}: the leg under way takes the request */
    boolean takeAbort() {
        if (abortRequested) {
            abortRequested = false;
            return true;
        }
        return false;
    }

    /** Stands still for {@code seconds} of simulated time (e.g. handing over an object), stepping the world. */
    public void idle(double seconds) {
        long steps = Math.round(seconds / SimWorld.DT);
        Pacer pacer = new Pacer();
        for (long i = 0; i < steps; i++) {
            sim.command(0, 0);
            stepOnce(pacer);
        }
    }

    /** @return a pacer for a run of steps (a stand at a place): it keeps them at the real-time factor */
    public Pacer pacer() {
        return new Pacer();
    }

    /**
     * Stands still for one physics step (waiting at a place), unless a leg's abort is pending.
     *
     * @return false, without a step, when an {@link #abort()} came: the stand is called off
     */
    public boolean standStep(Pacer pacer) {
        if (takeAbort()) {
            return false;
        }
        sim.command(0, 0);
        stepOnce(pacer);
        return true;
    }

    /** Steps the world once and tells the observers; called by the leg under way too. */
    void stepOnce(Pacer pacer) {
        sim.step();
        for (StepObserver o : observers) {
            o.afterStep(sim);
        }
        pacer.pace();
    }

    /** Sleeps so that simulated time runs at the chosen real-time factor. */
    public final class Pacer {
        private final long wallStart = System.nanoTime();
        private final double simStart = sim.time();

        void pace() {
            double f = realTimeFactor;
            if (f <= 0) {
                return;
            }
            long due = wallStart + (long) ((sim.time() - simStart) / f * 1e9);
            long wait = due - System.nanoTime();
            if (wait > 0) {
                try {
                    Thread.sleep(wait / 1_000_000, (int) (wait % 1_000_000));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    abortRequested = true;
                }
            }
        }
    }

}
