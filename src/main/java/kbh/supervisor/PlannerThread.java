package kbh.supervisor;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.LongSupplier;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;

/**
 * The planner thread of Fig. 5.3.3-2: on every change of the outstanding
 * requests it asks the KB Planner for a new service plan. Requests are
 * accepted here, because only the Policy-Base can say whether a request is
 * valid (a known user, known places). Jobs run one at a time, in arrival
 * order, so plans never interleave.
 */
final class PlannerThread extends InboxThread<PlannerThread.Job> {
    private final HospitalPlanner planner;
    private final RequestManager requests;
    private final Timeline timeline;
    private final LongSupplier simMillis;
    private final AtomicReference<ServicePlan> current = new AtomicReference<>(
            new ServicePlan(List.of(), List.of(), List.of()));

    PlannerThread(HospitalPlanner planner, RequestManager requests, Timeline timeline, LongSupplier simMillis) {
        super("planner");
        this.planner = planner;
        this.requests = requests;
        this.timeline = timeline;
        this.simMillis = simMillis;
    }

    /** @return the plan in force */
    ServicePlan currentPlan() {
        return current.get();
    }

    /** Plans a new request; the future says whether it was accepted. */
    CompletableFuture<Ack> submit(ServiceRequest r, String announcement) {
        return ask(() -> accept(r, announcement));
    }

    /** Re-plans the outstanding requests (after a completion, a failure, a cancel, or on demand). */
    CompletableFuture<ServicePlan> replan(String why) {
        return ask(() -> replanNow(why));
    }

    /**
     * Asks the Policy-Base why the plan is as it is, on this thread, with the outstanding
     * requests as the EDB (explain_plan:explain_plan/1).
     */
    CompletableFuture<List<String>> explain() {
        return ask(() -> {
            planner.setRequests(requests.outstanding());
            var r = planner.kb().once("explain_plan:explain_plan(L)");
            return r == null ? List.<String>of() : kbh.planner.Terms.strings(r.get("L"));
        });
    }

    /** Work for the planner thread and the future its caller waits on. */
    record Job(java.util.function.Supplier<?> work, CompletableFuture<Object> done) {
    }

    /** Runs work on this thread; the future fails with the work's exception, so no caller waits for ever. */
    @SuppressWarnings("unchecked")
    private <V> CompletableFuture<V> ask(java.util.function.Supplier<V> work) {
        CompletableFuture<Object> done = new CompletableFuture<>();
        post(new Job(work, done));
        return (CompletableFuture<V>) (CompletableFuture<?>) done;
    }

    @Override
    protected void handle(Job job) {
        try {
            job.done().complete(job.work().get());
        } catch (RuntimeException e) {
            job.done().completeExceptionally(e);
        }
    }

    @Override
    protected void abandon(Job job) {
        job.done().completeExceptionally(new IllegalStateException("the planner shut down before it planned"));
    }

    private Ack accept(ServiceRequest r, String announcement) {
        List<ServiceRequest> trial = new ArrayList<>(requests.outstanding());
        trial.add(r);
        try {
            planner.setRequests(trial);
            String why = planner.invalidReason(r.id());
            if (why != null) {
                planner.setRequests(requests.outstanding());
                requests.refuse(r, why);
                timeline.add(simMillis.getAsLong(), "refused", "Request " + r.id() + " refused: " + why);
                return Ack.refused(r.id(), why, current.get());
            }
            ServicePlan plan = planner.plan();
            requests.accept(r);
            current.set(plan);
            timeline.add(simMillis.getAsLong(), "request", announcement);
            return new Ack(true, r.id(), "request " + r.id() + " accepted", plan);
        } catch (PlannerTimeoutException | PolicyException e) {
            // The new request is not accepted; the plan in force stays, and the EDB goes back to it.
            planner.setRequests(requests.outstanding());
            requests.refuse(r, e.getMessage());
            timeline.add(simMillis.getAsLong(), "refused", "Request " + r.id() + " refused: " + e.getMessage());
            return Ack.refused(r.id(), e.getMessage(), current.get());
        }
    }

    private ServicePlan replanNow(String why) {
        try {
            planner.setRequests(requests.outstanding());
            ServicePlan plan = planner.plan();
            current.set(plan);
            return plan;
        } catch (PlannerTimeoutException | PolicyException e) {
            timeline.add(simMillis.getAsLong(), "planner_error", "Re-planning (" + why + ") failed, the last good plan stays: "
                    + e.getMessage());
            return current.get();
        }
    }
}
