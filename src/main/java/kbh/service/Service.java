package kbh.service;

import java.util.List;

/**
 * One executive service of the Service Provider (Fig. 5.3.3-1): a request
 * carried out as a sequence of change-location tasks. Services are ticked
 * task by task by the {@link ServiceCoordinator}; they never sleep.
 */
public abstract class Service {
    private final long requestId;
    private final String requestedBy;
    private final List<ChangeLocation> tasks;
    private int next;
    private String interruptedBy;

    /**
     * @param requestId the request this service carries out
     * @param requestedBy the user who asked for it
     * @param tasks its change-location tasks, in order
     */
    protected Service(long requestId, String requestedBy, List<ChangeLocation> tasks) {
        this.requestId = requestId;
        this.requestedBy = requestedBy;
        this.tasks = List.copyOf(tasks);
    }

    /** @return the service's name as people say it, e.g. "deliver medicine" */
    public abstract String displayName();

    /** @return the request id */
    public long requestId() {
        return requestId;
    }

    /** @return the requesting user's id */
    public String requestedBy() {
        return requestedBy;
    }

    /** @return all tasks */
    public List<ChangeLocation> tasks() {
        return tasks;
    }

    /** @return the task to do now; only when not finished */
    public ChangeLocation currentTask() {
        return tasks.get(next);
    }

    /** @return how many tasks are done */
    public int tasksDone() {
        return next;
    }

    /** @return true when no task has run yet */
    public boolean notStarted() {
        return next == 0;
    }

    /** Marks the current task done: the robot reached it and localized. */
    public void taskDone() {
        if (isFinished()) {
            throw new IllegalStateException("service " + requestId + " has no task left");
        }
        next++;
        interruptedBy = null;
    }

    /** @return true when every task is done */
    public boolean isFinished() {
        return next >= tasks.size();
    }

    /** Records that a higher-priority service took the robot before this one finished. */
    public void interrupt(Service by) {
        interruptedBy = "request " + by.requestId() + " (" + by.displayName() + " by " + by.requestedBy() + ")";
    }

    /** @return who interrupted this service last, or null */
    public String interruptedBy() {
        return interruptedBy;
    }
}
