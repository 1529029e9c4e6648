package kbh.service;

import java.util.List;

/**
 * Deliver object (Fig. 4.2-1): take an object at one place and hand it over
 * at another. Its last task is a hand-over, so the Policy-Base's hand-over
 * policy decides there whether the receiver can take it (in the office:
 * can_receive/1 and failure_action/3).
 */
public class DeliverObject extends Service {
    /** @param tasks from the Task-Procedure Base; the last one hands the object over */
    public DeliverObject(Spec spec, List<ChangeLocation> tasks) {
        super(spec, tasks);
    }

    /** @return whom the object is for */
    public String receiver() {
        return requestedFor();
    }

    @Override
    public boolean isHandOver(int task) {
        return task == tasks().size() - 1;
    }
}
