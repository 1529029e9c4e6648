package kbh.service;

/**
 * What the Service Coordinator asks of the Executive Supervisor for each
 * task (Fig. 4.2-3, step 13): change the robot's location.
 */
public interface TaskExecutor {
    /**
     * Moves the robot to the task's place and localizes it there; blocks until done.
     *
     * @return whether the robot arrived, and what happened
     */
    TaskOutcome changeLocation(ChangeLocation task);
}
