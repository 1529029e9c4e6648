package kbh.service;

import java.util.List;

/**
 * Deliver object (Fig. 4.2-1): take an object at one place and hand it over
 * at another. Its last task is a hand-over: where the setting has a
 * hand-over policy (the office: can_receive/1, then failure_action/3 when
 * the receiver cannot take it), that policy decides there; the hospital's
 * Policy-Base has none, so its deliveries are done on arrival.
 */
public class DeliverObject extends Service {
    /** @param tasks from the Task-Procedure Base; the last one hands the object over */
    public DeliverObject(Spec spec, List<ChangeLocation> tasks) {
        super(spec, tasks);
    }

    @Override
    public boolean isHandOver(int task) {
        return task == tasks().size() - 1;
    }
}
