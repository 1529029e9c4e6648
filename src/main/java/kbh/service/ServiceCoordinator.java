package kbh.service;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import kbh.supervisor.Timeline;

/**
 * The Service Coordinator (Fig. 4.1-1): runs the service loop task by task,
 * always serving the head of the plan in force. Plans may change while a task
 * runs; the coordinator only looks again at a task boundary, so the robot
 * finishes its current leg ("complete next localization", section 5.3.4)
 * before it follows a new plan. A service that loses the head of the plan
 * is interrupted, keeps its remaining tasks and resumes when it is first again.
 */
public final class ServiceCoordinator {
    private final ServicePlanSource plans;
    private final TaskExecutor executor;
    private final Timeline timeline;
    private final java.util.function.LongSupplier simMillis;
    private final Map<Long, Service> services = new HashMap<>();
    private final Map<Long, Integer> serviceNumbers = new HashMap<>();
    private Service current;

    /**
     * @param plans the plan in force and the request records
     * @param executor carries out change-location tasks
     * @param timeline where service events are recorded
     * @param simMillis the simulated clock
     */
    public ServiceCoordinator(ServicePlanSource plans, TaskExecutor executor, Timeline timeline,
            java.util.function.LongSupplier simMillis) {
        this.plans = plans;
        this.executor = executor;
        this.timeline = timeline;
        this.simMillis = simMillis;
    }

    /** @return the service being carried out, or null */
    public synchronized Service current() {
        return current;
    }

    /**
     * Runs one task of the service at the head of the plan.
     *
     * @return false when the plan holds nothing to do
     */
    public boolean runNextTask() {
        List<Long> order = plans.plannedOrder();
        if (order.isEmpty()) {
            synchronized (this) {
                current = null;
            }
            return false;
        }
        Service s;
        synchronized (this) {
            s = services.computeIfAbsent(order.get(0), id -> Services.of(plans.request(id)));
        }
        switchTo(s);
        ChangeLocation task = s.currentTask();
        TaskOutcome outcome = executor.changeLocation(task);
        if (outcome.aborted() || isForgotten(s)) {
            // Called off, not failed: a cancel already took the request out, a shut-down leaves it outstanding.
            clearCurrent();
            return true;
        }
        if (!outcome.arrived()) {
            forget(s.requestId());
            timeline.add(simMillis.getAsLong(), "service_failed", "Service #" + number(s) + " failed: " + outcome.detail());
            plans.failed(s.requestId(), outcome.detail());
            clearCurrent();
            return true;
        }
        s.taskDone();
        timeline.add(simMillis.getAsLong(), "task", "At " + task.place() + ": " + task.purpose());
        if (s.isFinished()) {
            forget(s.requestId());
            timeline.add(simMillis.getAsLong(), "service_completed", "Service #" + number(s) + " completed");
            plans.completed(s.requestId());
            clearCurrent();
        }
        return true;
    }

    /** Drops a cancelled request's service wherever it stands. */
    public synchronized void forget(long requestId) {
        services.remove(requestId);
        if (current != null && current.requestId() == requestId) {
            current = null;
        }
    }

    private synchronized boolean isForgotten(Service s) {
        return services.get(s.requestId()) != s;
    }

    private synchronized void clearCurrent() {
        current = null;
    }

    private void switchTo(Service s) {
        Service before;
        synchronized (this) {
            before = current;
            current = s;
        }
        if (before != null && before != s && !before.isFinished()) {
            before.interrupt(s);
            timeline.add(simMillis.getAsLong(), "service_interrupted", "Service #" + number(before)
                    + " interrupted by the higher-priority request " + s.requestId() + "; it resumes later");
        }
        if (s.notStarted() && !serviceNumbers.containsKey(s.requestId())) {
            serviceNumbers.put(s.requestId(), serviceNumbers.size() + 1);
            timeline.add(simMillis.getAsLong(), "service_started", "Execution of " + plans.describeUser(s.requestedBy())
                    + "'s request " + s.requestId() + " (service #" + number(s) + ", " + s.displayName() + ") started");
        } else if (before != s && !s.notStarted()) {
            timeline.add(simMillis.getAsLong(), "service_resumed", "Service #" + number(s) + " resumed");
        }
    }

    private int number(Service s) {
        return serviceNumbers.getOrDefault(s.requestId(), 0);
    }
}
