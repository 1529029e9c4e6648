package kbh.service;

import java.util.List;

/**
 * One executive service of the Service Provider (Fig. 5.3.3-1): a request
 * carried out as a sequence of change-location tasks, whose procedure the
 * Task-Procedure Base gives. The Service Coordinator carries it out task by
 * task on the robot controller thread; its progress is written only on the
 * planner thread, which applies the execution-time policies on arrival, and
 * read by the others. A service never sleeps.
 */
public class Service {
    private final Spec spec;
    private final List<ChangeLocation> tasks;
    private volatile int next;

    /**
     * What a service is for, as the Executive Supervisor accepted it.
     *
     * @param requestId the request this service carries out
     * @param name the service's name in the Task-Procedure Base, e.g. deliverMedicine
     * @param words the service as people say it, e.g. "deliver medicine"
     * @param requestedBy the user who asked for it
     * @param requestedFor whom it is for
     */
    public record Spec(long requestId, String name, String words, String requestedBy, String requestedFor) {
    }

    /** @param tasks its change-location tasks, in order (at least one) */
    public Service(Spec spec, List<ChangeLocation> tasks) {
        if (tasks.isEmpty()) {
            throw new IllegalArgumentException("service " + spec.name() + " of request " + spec.requestId()
                    + " has no task: the Task-Procedure Base gave none");
        }
        this.spec = spec;
        this.tasks = List.copyOf(tasks);
    }

    /** @return the service's name as people say it, e.g. "deliver medicine" */
    public String displayName() {
        return spec.words();
    }

    /** @return the service's name in the Task-Procedure Base */
    public String name() {
        return spec.name();
    }

    /** @return the request id */
    public long requestId() {
        return spec.requestId();
    }

    /** @return the requesting user's id */
    public String requestedBy() {
        return spec.requestedBy();
    }

    /** @return whom the service is for */
    public String requestedFor() {
        return spec.requestedFor();
    }

    /**
     * @return true when something changes hands at this task (the Policy-Base's hand-over policy named its
     *     kind when the service was made): the person there may not be able to take it
     */
    public boolean isHandOver(int task) {
        return tasks.get(task).handOverWith() != null;
    }

    /** @return who takes or gives what the robot carries at this task, or null when nothing changes hands */
    public String handOverWith(int task) {
        return tasks.get(task).handOverWith();
    }

    /** @return all tasks */
    public List<ChangeLocation> tasks() {
        return tasks;
    }

    /** @return how many tasks are done */
    public int tasksDone() {
        return next;
    }

    /** @return true when no task has run yet */
    public boolean notStarted() {
        return next == 0;
    }

    /** Marks the current task done: the robot reached it and did what the task asks. */
    public void taskDone() {
        if (isFinished()) {
            throw new IllegalStateException("service " + requestId() + " has no task left");
        }
        next++;
    }

    /** @return true when every task is done */
    public boolean isFinished() {
        return next >= tasks.size();
    }

}
