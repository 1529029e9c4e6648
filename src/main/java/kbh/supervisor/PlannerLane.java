package kbh.supervisor;

import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;

/**
 * One planner thread that several Executive Supervisors share: a fleet's robots ask one Policy-Base, and each of
 * their questions (its facts replaced, then asked) must run whole before the next robot's begins. The fleet's own
 * question, which robot serves which request, runs on it too. Whoever makes the lane starts and ends it; the
 * supervisors that use it leave it running when they shut down.
 */
public final class PlannerLane {
    private final PlannerThread thread = new PlannerThread();
    private boolean started;

    /** Starts the thread once; later calls do nothing. */
    public synchronized void start() {
        if (!started) {
            started = true;
            thread.start();
        }
    }

    /** Runs work on the lane, after what was asked before it; the future fails with the work's exception. */
    public <V> CompletableFuture<V> ask(Supplier<V> work) {
        return thread.ask(work);
    }

    /** Ends the thread; what is still queued is answered with a failure, so nobody waits for ever. */
    public void shutdown() {
        thread.shutdown();
    }

    PlannerThread thread() {
        return thread;
    }
}
