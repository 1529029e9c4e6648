package kbh.supervisor;

import java.util.Locale;
import java.util.Optional;
import java.util.function.LongSupplier;
import kbh.controller.Controller;
import kbh.controller.NavResult;
import kbh.service.ChangeLocation;
import kbh.service.ServiceCoordinator;
import kbh.service.TaskExecutor;
import kbh.service.TaskOutcome;
import kbh.sim.SimWorld;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The robot controller thread of Fig. 5.3.3-2: the only thread that steps
 * the simulated world. It runs the Service Coordinator's loop, carries out
 * each change-location task through the Controller, returns the robot to
 * its start when the plan is empty, and otherwise lets simulated time pass.
 */
final class RobotControllerThread extends Thread implements TaskExecutor {
    private static final Logger LOG = LoggerFactory.getLogger(RobotControllerThread.class);

    /** Told on the controller thread whenever the robot is at its start with nothing to do. */
    interface IdleListener {
        void idleAtStart();
    }

    private final Controller controller;
    private final WorldModel world;
    private final Place start;
    private final ServiceCoordinator coordinator;
    private final Timeline timeline;
    private final LongSupplier simMillis;
    private final ExecutiveSupervisor supervisor;
    private final BehaviorCoordinator behaviors;
    private volatile boolean started;
    private volatile boolean stopping;
    private volatile String activity = "waiting for the Start Service command";
    private volatile IdleListener idleListener = () -> { };
    /** Where the robot is driving now, or null; read by the HRI console's progress line. */
    private volatile Place target;
    private boolean atStart = true;
    private int leg;

    RobotControllerThread(ExecutiveSupervisor supervisor, BehaviorCoordinator behaviors, Controller controller,
            WorldModel world, Place start, ServiceCoordinator coordinator, Timeline timeline, LongSupplier simMillis) {
        super("robot-controller");
        setDaemon(true);
        this.supervisor = supervisor;
        this.behaviors = behaviors;
        this.controller = controller;
        this.world = world;
        this.start = start;
        this.coordinator = coordinator;
        this.timeline = timeline;
        this.simMillis = simMillis;
    }

    void startService() {
        started = true;
    }

    boolean serviceStarted() {
        return started;
    }

    void setIdleListener(IdleListener l) {
        idleListener = l;
    }

    String activity() {
        return activity;
    }

    Place target() {
        return target;
    }

    void shutdown() {
        if (!stopping) {
            stopping = true;
            controller.abort();
        }
    }

    /**
     * Stops stepping the world after the current step; called on this thread (from a step
     * observer or the idle listener) it ends the run at an exact simulated time.
     */
    void haltSimulation() {
        shutdown();
    }

    @Override
    public void run() {
        try {
            while (!stopping) {
                if (!started || supervisor.state() != SupervisorState.IN_SERVICE) {
                    controller.idle(SimWorld.DT);
                    continue;
                }
                if (coordinator.runNextTask()) {
                    atStart = false;
                    continue;
                }
                if (!atStart) {
                    returnToStart();
                    continue;
                }
                activity = "at the start point, " + start.label() + ", waiting for requests";
                idleListener.idleAtStart();
                if (!stopping) {
                    controller.idle(SimWorld.DT);
                }
            }
        } catch (RuntimeException e) {
            LOG.error("robot controller thread failed", e);
            supervisor.fault("the robot controller failed: " + e);
        }
    }

    private void returnToStart() {
        activity = "returning to the start point, " + start.label();
        target = start;
        NavResult r = behaviors.drive("return to the start point", () -> controller.goTo(start));
        target = null;
        if (r.arrived()) {
            atStart = true;
            timeline.add(simMillis.getAsLong(), "back_at_start", "Robot back at its start point, " + start.label()
                    + String.format(Locale.ROOT, " (localized %.2f m from it)", r.localizationError()));
        } else if (!stopping) {
            timeline.add(simMillis.getAsLong(), "nav_failed", "Could not return to " + start.name() + ": " + r.reason());
            supervisor.fault("the robot cannot reach its start point: " + r.reason());
        }
    }

    @Override
    public TaskOutcome changeLocation(ChangeLocation task) {
        Optional<Place> place = world.findPlace(task.place());
        if (place.isEmpty()) {
            return TaskOutcome.failed("the world has no place named " + task.place());
        }
        leg++;
        activity = "going to " + place.get().label() + " to " + task.purpose();
        timeline.add(simMillis.getAsLong(), "leg", "Target location #" + leg + " is " + place.get().label()
                + " (" + place.get().id() + "): " + task.purpose());
        target = place.get();
        NavResult r = behaviors.drive("change location to " + place.get().label(), () -> controller.goTo(place.get()));
        target = null;
        if (r.outcome() == kbh.controller.NavOutcome.ABORTED) {
            return new TaskOutcome(false, true, "called off on the way to " + task.place());
        }
        if (r.arrived()) {
            return new TaskOutcome(true, false, String.format(Locale.ROOT, "arrived and localized %.2f m from %s",
                    r.localizationError(), task.place()));
        }
        return TaskOutcome.failed(r.outcome().name().toLowerCase(Locale.ROOT) + " on the way to " + task.place()
                + ": " + r.reason());
    }
}
