package kbh.supervisor;

import kbh.controller.Controller;
import kbh.sim.SimWorld;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The robot controller thread of Fig. 5.3.3-2: the only thread that steps
 * the simulated world. While the supervisor is in service and the service
 * was started it ticks the service loop's work (a visit, a cancellation
 * procedure's step, the return), each tick one physics step or none; otherwise,
 * and whenever the loop has nothing to do, it lets simulated time pass.
 */
final class RobotControllerThread extends Thread {
    private static final Logger LOG = LoggerFactory.getLogger(RobotControllerThread.class);

    private final SupervisorCore core;
    private final ServiceLoop loop;
    private final Controller controller;
    private volatile boolean stopping;
    /** How long a piece of work under way at the stop may take to end, nanoseconds of wall-clock time. */
    private static final long FINISH_NANOS = 10_000_000_000L;

    RobotControllerThread(SupervisorCore core, ServiceLoop loop, Controller controller) {
        super("robot-controller");
        setDaemon(true);
        this.core = core;
        this.loop = loop;
        this.controller = controller;
    }

    /** @return true once the thread was told to stop stepping */
    boolean stopping() {
        return stopping;
    }

    /** Stops stepping the world after the current step; the leg under way is aborted. */
    void shutdown() {
        if (!stopping) {
            stopping = true;
            controller.abort();
        }
    }

    /**
     * The piece of work under way when the thread was told to stop is ticked to its end, as the blocking loop did:
     * the abort ends its leg or its wait at the next tick, and what it did is recorded and said (an aborted leg's
     * record, the outcome of an arrival the planner thread already applied). Bounded, for a question nobody answers.
     */
    private void finishWork() {
        long until = System.nanoTime() + FINISH_NANOS;
        while (loop.busy() && System.nanoTime() < until) {
            loop.tick();
        }
    }

    @Override
    public void run() {
        try {
            while (!stopping) {
                if (loop.busy()) {
                    // A piece of work begun goes on to its end, braked or not; one that leaves the robot waiting at
                    // its start lets this tick pass there.
                    if (!loop.tick()) {
                        core.idleAtStart();
                        controller.idle(SimWorld.DT);
                    }
                    continue;
                }
                if (!core.serviceStarted() || core.state() != SupervisorState.IN_SERVICE) {
                    controller.idle(SimWorld.DT);
                    continue;
                }
                if (loop.tick()) {
                    continue;
                }
                core.idleAtStart();
                if (!stopping) {
                    controller.idle(SimWorld.DT);
                }
            }
            finishWork();
        } catch (RuntimeException | Error e) {
            // The thread that steps the world ends here: brake, and say why, so nobody waits on a silent robot.
            LOG.debug("robot controller thread failed", e);
            core.fault("the robot controller failed: " + kbh.util.Failures.describe(e));
        } finally {
            // A fleet's other robots step on without this one: nobody waits for a thread that ended.
            controller.sim().floor().leave(controller.sim());
        }
    }
}
