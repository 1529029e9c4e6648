package kbh.service;

/** Deliver medicine is-a deliver object (Fig. 4.2-1): the object is a patient's medicine. */
public class DeliverMedicine extends DeliverObject {
    /** @see DeliverObject#DeliverObject */
    public DeliverMedicine(long requestId, String requestedBy, String patient, String from, String to) {
        super(requestId, requestedBy, patient, from, to, "medicine");
    }

    @Override
    public String displayName() {
        return "deliver medicine";
    }
}
