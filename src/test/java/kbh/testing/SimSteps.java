package kbh.testing;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.function.BooleanSupplier;
import kbh.controller.Controller;
import kbh.controller.StepObserver;

/**
 * Waits in simulated time, not on the wall clock: a condition is checked after
 * every physics step on the robot controller thread, and must hold within N
 * steps (WPILib's "within N ticks" helpers).
 */
public final class SimSteps {
    private SimSteps() {
    }

    /**
     * Blocks until the condition holds after a step.
     *
     * @param maxSteps how many physics steps the condition may take
     * @return the number of steps it took
     * @throws AssertionError when it did not hold within maxSteps steps
     */
    public static long within(Controller controller, long maxSteps, String what, BooleanSupplier condition) {
        CompletableFuture<Long> done = new CompletableFuture<>();
        long[] steps = {0};
        StepObserver o = sim -> {
            if (done.isDone()) {
                return;
            }
            steps[0]++;
            if (condition.getAsBoolean()) {
                done.complete(steps[0]);
            } else if (steps[0] >= maxSteps) {
                done.completeExceptionally(new AssertionError("not within " + maxSteps + " steps: " + what));
            }
        };
        controller.addStepObserver(o);
        try {
            return done.join();
        } catch (CompletionException e) {
            throw (AssertionError) e.getCause();
        } finally {
            controller.removeStepObserver(o);
        }
    }

    /**
     * Does something on the robot controller thread between two steps, then blocks until the condition holds
     * after a later step: nothing runs in between, so a fast headless robot cannot finish what the condition
     * waits for before the test looks (as it could when the action ran on the test's thread first).
     *
     * @param first done once, before the first step the condition sees
     */
    public static long within(Controller controller, long maxSteps, String what, Runnable first,
            BooleanSupplier condition) {
        boolean[] done = {false};
        return within(controller, maxSteps, what, () -> {
            if (!done[0]) {
                first.run();
                done[0] = true;
                return false;
            }
            return condition.getAsBoolean();
        });
    }

    /** @return the index of the first element equal to x; fails the test when there is none */
    public static <T> int indexOf(java.util.List<T> list, T x) {
        int i = list.indexOf(x);
        if (i < 0) {
            throw new AssertionError(x + " is missing from " + list);
        }
        return i;
    }
}
