package kbh.service;

import java.util.List;

/**
 * Deliver object (Fig. 4.2-1): take an object at one place and hand it over
 * at another. Which of its tasks are hand-overs is not this class's
 * knowledge: the hand-over policy names them by their task kinds (take,
 * hand), and the setting marks them on the tasks.
 */
public class DeliverObject extends Service {
    /** @param tasks from the Task-Procedure Base, each marked when it is a hand-over */
    public DeliverObject(Spec spec, List<ChangeLocation> tasks) {
        super(spec, tasks);
    }
}
