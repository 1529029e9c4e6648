package kbh.hri;

import java.util.concurrent.atomic.AtomicReference;
import kbh.controller.Controller;
import kbh.sim.SimWorld;

/**
 * The office robot's controller thread: the only thread that steps the
 * simulated world. It carries out one delivery round at a time and lets
 * simulated time pass in between, so the office clock runs like the hospital's.
 */
final class OfficeRobotThread extends Thread {
    private final Controller controller;
    private final AtomicReference<Runnable> next = new AtomicReference<>();
    private volatile boolean busy;
    private volatile boolean stopping;

    OfficeRobotThread(Controller controller) {
        super("robot-controller");
        setDaemon(true);
        this.controller = controller;
    }

    /** @return true from {@link #submit} until the round is over */
    boolean busy() {
        return busy;
    }

    /** Hands a delivery round to the robot; it must not be busy. */
    void submit(Runnable round) {
        if (busy) {
            throw new IllegalStateException("the robot is already out on a round");
        }
        busy = true;
        next.set(round);
    }

    void shutdown() {
        stopping = true;
        controller.abort();
        if (Thread.currentThread() != this) {
            try {
                join(10_000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    @Override
    public void run() {
        while (!stopping) {
            Runnable r = next.getAndSet(null);
            if (r == null) {
                controller.idle(SimWorld.DT);
                continue;
            }
            try {
                r.run();
            } finally {
                busy = false;
            }
        }
    }
}
