package kbh.supervisor;

import java.util.ArrayList;
import java.util.List;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.service.Service;
import kbh.service.TaskOutcome;
import kbh.service.TaskRef;
import kbh.service.TaskResult;
import kbh.service.Visit;

/**
 * What happens when the robot reaches a visit, on the planner thread: the
 * setting's execution-time policies decide each task (done, failed, tried
 * again later, or the round called off) and the requests, the services'
 * progress and the plan follow. Part of {@link Planning}, whose state it
 * works on.
 */
final class Arrivals {
    private final Planning p;

    Arrivals(Planning planning) {
        this.p = planning;
    }

    /** @return what became of each task of the visit, in its order (planner thread) */
    List<TaskResult> arrive(Visit visit, TaskOutcome how) {
        List<TaskResult> out = new ArrayList<>();
        try {
            List<Request> roundNow = p.roundList();
            boolean aborted = false;
            for (int i = 0; i < visit.tasks().size() && !aborted; i++) {
                TaskRef t = visit.tasks().get(i);
                if (!p.toDo(t)) {
                    continue; // cancelled while the robot drove, or done already (a stale plan)
                }
                Service s = p.services().get(t.requestId());
                TaskResult r = p.setting().arrived(t, visit, s, p.requests().get(t.requestId()), how, roundNow);
                out.add(apply(r, s, visit));
                aborted = r.outcome() == TaskResult.Outcome.ABORT_ROUND;
            }
            // Only now does the visit leave the round: had a policy failed above, it would be made again.
            p.round().visited(visit);
            if (aborted) {
                rescheduleRound(out.get(out.size() - 1).reason());
            }
        } catch (PlannerTimeoutException | PolicyException e) {
            // The tasks stay undone and in the plan: after a release the robot tries them again.
            p.core().fault("the KB Planner failed on arrival: " + e.getMessage() + " (release the brake to go on)");
        }
        p.replanning().afterArrival(p, visit);
        return out;
    }

    private TaskResult apply(TaskResult r, Service s, Visit visit) {
        long id = r.ref().requestId();
        switch (r.outcome()) {
            case DONE -> {
                s.taskDone();
                if (s.isFinished()) {
                    p.requests().complete(id, r.ref().attempt() > 1 ? "on attempt " + r.ref().attempt() : null);
                    p.round().completed();
                }
            }
            case FAILED -> {
                p.requests().fail(id, r.reason());
                p.breakOff(id);
            }
            case RETRY_LATER -> {
                if (!p.round().retryLater(visit, r.ref(), p.setting().retryLimit())) {
                    p.requests().fail(id, r.reason() + " (given up after " + p.setting().retryLimit() + " attempts, the"
                            + " Policy-Base's retry_limit/1, though failure_action/3 asked for another)");
                }
            }
            case ABORT_ROUND -> {
                // Every request of the round goes back to wait, this one included (rescheduleRound).
            }
            default -> throw new IllegalStateException("unknown outcome " + r.outcome());
        }
        return r.finished(s.isFinished());
    }

    /** abort_and_return: what is left of the round waits for the next one; the robot goes home. */
    private void rescheduleRound(String why) {
        p.round().callOff(p.requests(), why);
        p.memory().recorder().replanned("abort and return: " + why, p.core().simMillis());
        p.putInForce(p.plan(p.waiting()));
    }
}
