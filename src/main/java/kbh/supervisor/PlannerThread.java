package kbh.supervisor;

import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;

/**
 * The planner thread of Fig. 5.3.3-2: every call of the KB Planner (plan,
 * validate, explain) runs here, one at a time and in arrival order, so plans
 * never interleave and JPL is only ever entered from one supervisor thread.
 * What is planned is the setting's (see Planning and Setting).
 */
final class PlannerThread extends InboxThread<PlannerThread.Job> {
    /** Work for the planner thread and the future its caller waits on. */
    record Job(Supplier<?> work, CompletableFuture<Object> done) {
    }

    PlannerThread() {
        super("planner");
    }

    /** Runs work on this thread; the future fails with the work's exception, so no caller waits for ever. */
    @SuppressWarnings("unchecked")
    <V> CompletableFuture<V> ask(Supplier<V> work) {
        CompletableFuture<Object> done = new CompletableFuture<>();
        post(new Job(work, done));
        return (CompletableFuture<V>) (CompletableFuture<?>) done;
    }

    @Override
    protected void handle(Job job) {
        try {
            job.done().complete(job.work().get());
        } catch (RuntimeException | Error e) {
            // Even an Error (a stack overflow deep in a policy) answers the caller: nobody waits for ever.
            job.done().completeExceptionally(e);
        }
    }

    @Override
    protected void abandon(Job job) {
        job.done().completeExceptionally(new IllegalStateException("the planner shut down before it planned"));
    }
}
