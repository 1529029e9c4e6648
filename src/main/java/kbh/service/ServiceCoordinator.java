package kbh.service;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.LongSupplier;
import kbh.memory.ExperienceRecorder;
import kbh.util.Timeline;

/**
 * The Service Coordinator (Fig. 4.1-1): runs the service loop of every
 * setting visit by visit, always the head of the executive plan being carried
 * out. Plans may change while the robot drives; the coordinator only looks
 * again at a task boundary, so the robot finishes its current leg ("complete
 * next localization", section 5.3.4) before it follows a new plan. A service
 * that loses the head of the plan is interrupted, keeps its remaining tasks
 * and resumes when it is first again. What happens on arrival (a hand-over
 * the receiver cannot take, a place not reached) the Policy-Base decides,
 * through {@link Plans#arrived}. Runs on the robot controller thread.
 */
public final class ServiceCoordinator {
    /** The Executive Supervisor's side of the loop; its answers are computed on the planner thread. */
    public interface Plans {
        /** @return the head of the executive plan being carried out, or null when there is nothing to do */
        Visit nextVisit();

        /** @return the service of an accepted request */
        Service service(long requestId);

        /**
         * Applies the execution-time policies to the visit's tasks, updates the requests and the plan.
         *
         * @param how how the change of location ended (arrived, or why not)
         * @return what became of each task, in the visit's order, answered on the planner thread (the robot
         *     controller thread picks the answer up on a later tick)
         */
        java.util.concurrent.CompletableFuture<List<TaskResult>> arrived(Visit visit, TaskOutcome how);

        /** @return a person's role and name for messages, e.g. "nurse A. Mim" */
        String describeUser(String userId);

        /** @return true when the timeline reports each service's start, interruption and end (the hospital) */
        boolean reportsEachService();

        /** @return true while the request is outstanding (not completed, failed or cancelled) */
        boolean isOutstanding(long requestId);
    }

    private final Plans plans;
    private final Timeline timeline;
    private final LongSupplier simMillis;
    private final ExperienceRecorder experiences;
    private final Map<Long, Integer> serviceNumbers = new HashMap<>();
    /** Who took the robot from a service that is not finished, by request id; written on this thread only. */
    private final Map<Long, String> interruptions = new java.util.concurrent.ConcurrentHashMap<>();
    private volatile Service current;

    /**
     * @param plans the plan in force and the services
     * @param timeline where service events are recorded
     * @param simMillis the simulated clock
     * @param experiences where each hand-over and service end is written for the Memory Manager (the legs are the
     *     executor's)
     */
    public ServiceCoordinator(Plans plans, Timeline timeline, LongSupplier simMillis, ExperienceRecorder experiences) {
        this.plans = plans;
        this.timeline = timeline;
        this.simMillis = simMillis;
        this.experiences = experiences;
    }

    /** @return the service being carried out, or null */
    public Service current() {
        return current;
    }

    /**
     * Begins the next visit of the plan: its service becomes the current one (the timeline says when it starts,
     * resumes, or interrupts another).
     *
     * @return the visit, or null when the plan holds nothing to do
     */
    public Visit beginNextVisit() {
        Visit visit = plans.nextVisit();
        if (visit == null) {
            current = null;
            return null;
        }
        switchTo(plans.service(visit.tasks().get(0).requestId()));
        return visit;
    }

    /**
     * The change of location was called off, not failed: a cancel already took the request out, a shut-down leaves
     * it outstanding, and a request the Policy-Base lets preempt the leg (preempts_leg/3) turns the robot: the
     * service stays current, so the next one it serves is said to interrupt it.
     */
    public void calledOff(Visit visit) {
        Service s = plans.service(visit.tasks().get(0).requestId());
        current = s != null && plans.isOutstanding(s.requestId()) ? s : null;
    }

    /**
     * The Policy-Base's outcome of each task of the visit came: each is remembered and said.
     *
     * @param how how the change of location ended
     * @param results what became of each task, in the visit's order
     */
    public void arrived(Visit visit, TaskOutcome how, List<TaskResult> results) {
        Service s = plans.service(visit.tasks().get(0).requestId());
        // A service goes on only when its task here was done and was not its last: one withdrawn while the robot
        // stood here (waiting at a hand-over) has no result, and is not "interrupted" by the next service.
        boolean goesOn = false;
        for (TaskResult r : results) {
            remember(r, how);
            record(r);
            if (s != null && r.ref().requestId() == s.requestId()) {
                goesOn = r.outcome() == TaskResult.Outcome.DONE && !r.serviceFinished();
            }
        }
        // A service that goes on stays current, so that a plan change before its next task interrupts it.
        current = goesOn ? s : null;
    }

    /**
     * @return who took the robot from this request's service before it finished ("request 3 (guide patient by
     *     d01)"), or null when it was not interrupted or has resumed
     */
    public String interruptedBy(long requestId) {
        return interruptions.get(requestId);
    }


    /** The experience of the task: a hand-over attempt when the robot got there, and the end of its service. */
    private void remember(TaskResult r, TaskOutcome how) {
        long id = r.ref().requestId();
        long now = simMillis.getAsLong();
        Service s = plans.service(id);
        if (how.arrived() && s != null && s.isHandOver(r.ref().task())) {
            // The person could take (or give) it unless the hand-over policy answered otherwise.
            experiences.handOver(id, s.handOverWith(r.ref().task()), r.outcome() == TaskResult.Outcome.DONE, now);
        }
        if (r.outcome() == TaskResult.Outcome.FAILED) {
            experiences.ended(id, "failed", r.reason(), now);
        } else if (r.serviceFinished()) {
            experiences.ended(id, "completed", null, now);
        }
    }

    private void record(TaskResult r) {
        long id = r.ref().requestId();
        long now = simMillis.getAsLong();
        if (r.event() != null) {
            timeline.add(now, r.event().kind(), r.event().text(), id);
        }
        if (!plans.reportsEachService()) {
            return;
        }
        if (r.outcome() == TaskResult.Outcome.FAILED) {
            timeline.add(now, kbh.util.EventKind.SERVICE_FAILED, "Service #" + number(id) + " failed: " + r.reason(), id);
        } else if (r.serviceFinished()) {
            timeline.add(now, kbh.util.EventKind.SERVICE_COMPLETED, "Service #" + number(id) + " completed", id);
        }
    }

    /** @return what the robot does at the visit's place, said to people */
    public String purposes(Visit v) {
        List<String> out = new ArrayList<>();
        for (TaskRef t : v.tasks()) {
            out.add(plans.service(t.requestId()).tasks().get(t.task()).purpose());
        }
        return String.join("; ", out);
    }

    private void switchTo(Service s) {
        Service before = current;
        current = s;
        boolean interrupts = before != null && before != s && !before.isFinished();
        if (interrupts) {
            interruptions.put(before.requestId(), "request " + s.requestId() + " (" + s.displayName() + " by "
                    + s.requestedBy() + ")");
        }
        boolean resumes = before != s && !s.notStarted();
        if (resumes) {
            interruptions.remove(s.requestId());
        }
        if (!plans.reportsEachService()) {
            return;
        }
        long now = simMillis.getAsLong();
        if (interrupts) {
            timeline.add(now, kbh.util.EventKind.SERVICE_INTERRUPTED, "Service #" + number(before.requestId())
                    + " interrupted by the higher-priority request " + s.requestId() + "; it resumes later",
                    before.requestId());
        }
        if (!serviceNumbers.containsKey(s.requestId())) {
            serviceNumbers.put(s.requestId(), serviceNumbers.size() + 1);
            timeline.add(now, kbh.util.EventKind.SERVICE_STARTED, "Execution of " + plans.describeUser(s.requestedBy()) + "'s request "
                    + s.requestId() + " (service #" + number(s.requestId()) + ", " + s.displayName() + ") started",
                    s.requestId());
        } else if (resumes) {
            timeline.add(now, kbh.util.EventKind.SERVICE_RESUMED, "Service #" + number(s.requestId()) + " resumed", s.requestId());
        }
    }

    private int number(long requestId) {
        return serviceNumbers.getOrDefault(requestId, 0);
    }
}
