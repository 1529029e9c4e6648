package kbh.fleet;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * Where a front-end (a console, the server) hands work to a running fleet: the fleet's methods run on the floor's
 * stepping thread while every robot waits for the step, so the work is queued here and carried out after the next
 * physics step, once the fleet has applied the brakes and releases heard meanwhile ({@link Fleet#settle()}). The
 * caller waits for the answer.
 */
public final class FloorDesk {
    /** The floor took no step in time to carry out what was posted: its sentence says so, for a person. */
    public static final class NoStep extends IllegalStateException {
        NoStep(String message) {
            super(message);
        }
    }

    /** How long a caller waits for the floor to carry out what it posted: far above one step. */
    static final long ANSWER_MS = 30_000;

    private final Fleet fleet;
    private final Consumer<RuntimeException> settleFailed;
    private final ConcurrentLinkedQueue<Runnable> work = new ConcurrentLinkedQueue<>();
    /** Set once a settle failed, so that a failing fleet is said once, not every step. */
    private volatile boolean failed;

    /**
     * @param fleet the fleet, whose floor this desk joins as a step observer
     * @param settleFailed told, once, when the fleet could not hand on requests after a step
     */
    public FloorDesk(Fleet fleet, Consumer<RuntimeException> settleFailed) {
        this.fleet = fleet;
        this.settleFailed = settleFailed;
        fleet.robots().get(0).sim().floor().addStepObserver(this::afterStep);
    }

    /**
     * After each physics step, on the stepping thread: the fleet's hand-ons first, so that what is posted next is
     * decided knowing every brake given before it (a brake is heard at once, applied at a settle), then the work.
     */
    private void afterStep() {
        // What was posted by now, taken before the settle: work posted during it waits for the next step, so that a
        // brake heard before the work was posted is always applied before the work runs (the settle may otherwise
        // have passed a robot before its brake was heard, and the work then run at once).
        List<Runnable> posted = new ArrayList<>();
        for (Runnable r; (r = work.poll()) != null; ) {
            posted.add(r);
        }
        try {
            fleet.settle();
            failed = false; // a settle that works again: the next failure is said again
        } catch (RuntimeException e) {
            if (!failed) {
                failed = true;
                settleFailed.accept(e);
            }
        }
        posted.forEach(Runnable::run);
    }

    /**
     * @return what the work answered, carried out on the floor's stepping thread after the next step
     * @throws IllegalStateException when the floor took no step in time (then the work is not done later)
     */
    public <T> T onFloor(Supplier<T> job) {
        CompletableFuture<T> answer = new CompletableFuture<>();
        Runnable queued = () -> {
            try {
                answer.complete(job.get());
            } catch (RuntimeException | Error e) {
                answer.completeExceptionally(e); // the caller hears of it; the stepping robot goes on
            }
        };
        work.add(queued);
        try {
            try {
                return answer.get(ANSWER_MS, TimeUnit.MILLISECONDS);
            } catch (TimeoutException e) {
                if (work.remove(queued)) { // never begun: it will not be done later behind the person's back
                    throw new NoStep("the fleet's floor took no step for " + ANSWER_MS / 1000 + " s"
                            + (fleet.robots().stream().anyMatch(m -> m.supervisor().robotControllerRunning())
                                    ? "" : ": no robot's controller runs") + "; nothing was done");
                }
                try {
                    return answer.get(ANSWER_MS, TimeUnit.MILLISECONDS); // begun on the stepping thread: it answers
                } catch (TimeoutException stuck) {
                    throw new NoStep("the fleet's floor began this but did not finish it within " + ANSWER_MS / 500
                            + " s; it may still be done");
                }
            }
        } catch (ExecutionException e) {
            if (e.getCause() instanceof Error err) {
                throw err;
            }
            throw e.getCause() instanceof RuntimeException r ? r : new IllegalStateException(e.getCause());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while the fleet worked");
        }
    }
}
