package kbh.service;

import java.util.List;

/** Deliver medicine is-a deliver object (Fig. 4.2-1): the object is a patient's medicine. */
public class DeliverMedicine extends DeliverObject {
    /** @see DeliverObject#DeliverObject */
    public DeliverMedicine(Spec spec, List<ChangeLocation> tasks) {
        super(spec, tasks);
    }
}
