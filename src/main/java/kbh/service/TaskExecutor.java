package kbh.service;

/**
 * What the Service Coordinator asks of the Executive Supervisor for each
 * visit (Fig. 4.2-3, step 13): change the robot's location.
 */
public interface TaskExecutor {
    /**
     * Moves the robot to the visit's place and localizes it there; blocks until done.
     *
     * @param purposes what the robot does there, said to people
     * @return whether the robot arrived, and what happened
     */
    TaskOutcome changeLocation(Visit visit, String purposes);
}
