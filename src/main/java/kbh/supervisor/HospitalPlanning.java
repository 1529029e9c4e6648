package kbh.supervisor;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicReference;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;

/**
 * What the hospital's planner thread plans: on every change of the
 * outstanding requests it asks the KB Planner for a new service plan.
 * Requests are accepted here, because only the Policy-Base can say whether a
 * request is valid (a known user, known places). All work runs on the
 * supervisor's planner thread.
 */
final class HospitalPlanning {
    private final SupervisorCore core;
    private final HospitalPlanner planner;
    private final RequestManager requests;
    private final AtomicReference<ServicePlan> current = new AtomicReference<>(
            new ServicePlan(List.of(), List.of(), List.of()));

    HospitalPlanning(SupervisorCore core, HospitalPlanner planner, RequestManager requests) {
        this.core = core;
        this.planner = planner;
        this.requests = requests;
    }

    /** @return the plan in force */
    ServicePlan currentPlan() {
        return current.get();
    }

    /** Plans a new request; the future says whether it was accepted. */
    CompletableFuture<Ack> submit(ServiceRequest r, String announcement) {
        return core.onPlannerThread(() -> accept(r, announcement));
    }

    /** Re-plans the outstanding requests (after a completion, a failure, a cancel, or on demand). */
    CompletableFuture<ServicePlan> replan(String why) {
        return core.onPlannerThread(() -> replanNow(why));
    }

    /**
     * Asks the Policy-Base why the plan is as it is, with the outstanding requests as the EDB
     * (explain_plan:explain_plan/1).
     */
    CompletableFuture<List<String>> explain() {
        return core.onPlannerThread(() -> {
            planner.setRequests(requests.outstanding());
            var r = planner.kb().once("explain_plan:explain_plan(L)");
            return r == null ? List.<String>of() : kbh.planner.Terms.strings(r.get("L"));
        });
    }

    /** Asks the Policy-Base whether a user may withdraw a request (service_execution_policy:may_cancel/2). */
    CompletableFuture<Boolean> mayCancel(String userId, long requestId) {
        return core.onPlannerThread(() -> {
            planner.setRequests(requests.outstanding());
            return planner.kb().holds("service_execution_policy:may_cancel(?, ?)", kbh.planner.Terms.atom(userId),
                    kbh.planner.Terms.integer(requestId));
        });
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
                core.timeline().add(core.simMillis(), "refused", "Request " + r.id() + " refused: " + why);
                return Ack.refused(r.id(), why, current.get());
            }
            ServicePlan plan = planner.plan();
            requests.accept(r);
            current.set(plan);
            core.timeline().add(core.simMillis(), "request", announcement);
            return new Ack(true, r.id(), "request " + r.id() + " accepted", plan);
        } catch (PlannerTimeoutException | PolicyException e) {
            // The new request is not accepted; the plan in force stays, and the EDB goes back to it.
            planner.setRequests(requests.outstanding());
            requests.refuse(r, e.getMessage());
            core.timeline().add(core.simMillis(), "refused", "Request " + r.id() + " refused: " + e.getMessage());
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
            core.timeline().add(core.simMillis(), "planner_error", "Re-planning (" + why
                    + ") failed, the last good plan stays: " + e.getMessage());
            return current.get();
        }
    }
}
