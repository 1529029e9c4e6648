package kbh.supervisor;

import kbh.util.Timeline;
import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;
import kbh.controller.Controller;

/**
 * The machinery of the Executive Supervisor (Fig. 5.3.3-2, 5.3.3-3): the
 * state machine, the four threads, the Behavior Coordinator, the brake,
 * faults and shut-down. What the planner thread plans is the {@link Setting}'s,
 * through {@link Planning}; what the robot controller thread runs is the
 * {@link ServiceLoop}.
 */
final class SupervisorCore {
    private final StateMachine states = new StateMachine();
    private final Timeline timeline;
    private final Controller controller;
    private final BehaviorCoordinator behaviors;
    private final PlannerThread plannerThread;
    /** Whether the planner thread is this supervisor's own (it starts and ends it) or a fleet's lane. */
    private final PlannerLane sharedLane;
    private final HriPanelThread hriThread = new HriPanelThread();
    private final EmergencyBrakeThread brakeThread;
    private volatile RobotControllerThread controllerThread;
    private final java.util.concurrent.atomic.AtomicBoolean started = new java.util.concurrent.atomic.AtomicBoolean();
    private volatile Runnable idleListener = () -> { };
    /** Told of every brake that took effect, with its reason (the Memory Manager's experiences note it). */
    private volatile java.util.function.Consumer<String> brakeListener = why -> { };

    SupervisorCore(Controller controller, Timeline timeline) {
        this(controller, timeline, null);
    }

    /** @param lane the fleet's planner thread this supervisor shares, or null for one of its own */
    SupervisorCore(Controller controller, Timeline timeline, PlannerLane lane) {
        this.sharedLane = lane;
        this.plannerThread = lane == null ? new PlannerThread() : lane.thread();
        this.controller = controller;
        this.timeline = timeline;
        this.behaviors = new BehaviorCoordinator(controller);
        this.brakeThread = new EmergencyBrakeThread(behaviors, states, timeline, this::simMillis);
    }

    /**
     * IDLE to IN_SERVICE: starts the four threads.
     *
     * @param loop what the robot controller thread runs
     * @param announcement the "activated" event of the timeline
     */
    void activate(ServiceLoop loop, String announcement) {
        states.activate();
        // Recorded before the controller thread starts stepping, so it always reads 00:00:00.
        timeline.add(simMillis(), kbh.util.EventKind.ACTIVATED, announcement);
        controllerThread = new RobotControllerThread(this, loop, controller);
        if (sharedLane == null) {
            plannerThread.start();
        } else {
            sharedLane.start();
        }
        hriThread.start();
        brakeThread.start();
        controllerThread.start();
    }

    SupervisorState state() {
        return states.state();
    }

    Timeline timeline() {
        return timeline;
    }

    Controller controller() {
        return controller;
    }

    /** Runs work on the planner thread, the only supervisor thread that asks the KB Planner. */
    <V> CompletableFuture<V> onPlannerThread(Supplier<V> work) {
        return plannerThread.ask(work);
    }

    /** Hands a person's request to the HRI panel thread, which passes it to intake in arrival order. */
    <T> CompletableFuture<T> onHriThread(Supplier<CompletableFuture<T>> intake, T ifShutDown) {
        return hriThread.submit(intake, ifShutDown);
    }

    /** @return the Behavior Coordinator: the one arbiter of the robot's resources */
    BehaviorCoordinator behaviors() {
        return behaviors;
    }

    /** @return the behaviour that holds the drive base now, or null */
    String baseHolder() {
        return behaviors.holder();
    }

    /**
     * Start Service: from now on the robot controller thread runs the service loop.
     *
     * @return true for the call that started it, false when it had started already
     */
    boolean startService() {
        return startService(() -> { });
    }

    /**
     * Starts the service loop once; the announcement is recorded before the robot controller thread can see
     * that it started, so that "Start Service" stands on the timeline before the first service it begins.
     */
    synchronized boolean startService(Runnable announcement) {
        if (started.get()) {
            return false;
        }
        announcement.run();
        started.set(true);
        return true;
    }

    boolean serviceStarted() {
        return started.get();
    }

    void onIdleAtStart(Runnable listener) {
        idleListener = listener;
    }

    /** Called by the robot controller thread each time the loop has nothing to do. */
    void idleAtStart() {
        idleListener.run();
    }

    /** @return true while the robot controller thread steps the world (false before activation and once it died) */
    boolean controllerRunning() {
        RobotControllerThread t = controllerThread;
        return t != null && t.isAlive();
    }

    /** @return true once the robot controller thread was told to stop stepping */
    boolean halting() {
        RobotControllerThread t = controllerThread;
        return t != null && t.stopping();
    }

    /** Stops the simulation at the current step (meant for the robot controller thread). */
    void haltSimulation() {
        RobotControllerThread t = controllerThread;
        if (t != null) {
            t.shutdown();
        }
    }

    void onBrake(java.util.function.Consumer<String> listener) {
        brakeListener = listener;
    }

    CompletableFuture<Boolean> brake(String reason) {
        return brakeThread.brake(reason).thenApply(done -> {
            if (done) {
                brakeListener.accept(reason);
            }
            return done;
        });
    }

    CompletableFuture<Boolean> release(String reason) {
        return brakeThread.release(reason);
    }

    /** Halts the robot and brakes, from any thread; the robot stays halted until released. */
    void fault(String why) {
        brakeThread.haltNow();
        states.brakeIfInService();
        timeline.add(simMillis(), kbh.util.EventKind.FAULT, "Robot braked: " + why);
        brakeListener.accept("fault: " + why);
    }

    /** Shuts down through BRAKED to IDLE and stops the threads. */
    void shutdown() {
        if (states.state() == SupervisorState.IDLE) {
            return;
        }
        brakeThread.haltNow();
        states.shutdown();
        RobotControllerThread t = controllerThread;
        t.shutdown();
        if (Thread.currentThread() != t) {
            try {
                t.join(10_000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        hriThread.shutdown();
        if (sharedLane == null) {
            plannerThread.shutdown();
        }
        brakeThread.shutdown();
        timeline.add(simMillis(), kbh.util.EventKind.SHUTDOWN, "Executive Supervisor shut down (through BRAKED to IDLE)");
    }

    long simMillis() {
        return Math.round(controller.sim().time() * 1000);
    }
}
