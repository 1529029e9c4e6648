package kbh.supervisor;

import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;

/**
 * The HRI panel thread of Fig. 5.3.3-2: receives people's requests from
 * the HRI Panel (the console, a scenario script, or any other thread) and
 * hands each to the supervisor's intake, one at a time, in arrival order.
 */
final class HriPanelThread extends InboxThread<HriPanelThread.Submission<?>> {
    record Submission<T>(Supplier<CompletableFuture<T>> intake, T ifShutDown, CompletableFuture<T> done) {
        void take() {
            // Wait for the intake (the planner) so that requests are taken in the order people made them.
            done.complete(intake.get().join());
        }

        void abandon() {
            done.complete(ifShutDown);
        }
    }

    HriPanelThread() {
        super("hri-panel");
    }

    /**
     * @param intake the supervisor's request intake (validates, numbers, plans); runs on this thread
     * @param ifShutDown the answer when the supervisor shuts down before the request is taken
     */
    <T> CompletableFuture<T> submit(Supplier<CompletableFuture<T>> intake, T ifShutDown) {
        CompletableFuture<T> done = new CompletableFuture<>();
        post(new Submission<>(intake, ifShutDown, done));
        return done;
    }

    @Override
    protected void abandon(Submission<?> s) {
        s.abandon();
    }

    @Override
    protected void handle(Submission<?> s) {
        try {
            s.take();
        } catch (RuntimeException e) {
            s.done().completeExceptionally(e);
        }
    }
}
