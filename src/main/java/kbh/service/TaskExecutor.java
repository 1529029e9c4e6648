package kbh.service;

/**
 * What the Service Coordinator asks of the Executive Supervisor for each
 * visit (Fig. 4.2-3, step 13): change the robot's location.
 */
public interface TaskExecutor {
    /**
     * Moves the robot to the visit's place and localizes it there, ticking the leg until it ends.
     *
     * @param purposes what the robot does there, said to people
     * @return whether the robot arrived, and what happened
     */
    TaskOutcome changeLocation(Visit visit, String purposes);

    /**
     * Picks up the planner thread's answer to a question on a later tick of the robot controller thread: no thread
     * joins another, and simulated time stands still until the answer is there.
     *
     * @param what the question, said to people
     * @throws java.util.concurrent.CompletionException when the planner thread failed to answer
     */
    <T> T answer(String what, java.util.concurrent.CompletableFuture<T> question);
}
