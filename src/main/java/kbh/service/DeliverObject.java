package kbh.service;

import java.util.List;

/** Deliver object: take an object at one place and hand it over at another (Fig. 4.2-1). */
public class DeliverObject extends Service {
    /**
     * @param requestId the request
     * @param requestedBy who gives the object
     * @param receiver who receives it
     * @param from where it is taken
     * @param to where it is handed over
     * @param object what is carried
     */
    public DeliverObject(long requestId, String requestedBy, String receiver, String from, String to, String object) {
        super(requestId, requestedBy, List.of(new ChangeLocation(from, "take the " + object + " from " + requestedBy),
                new ChangeLocation(to, "hand the " + object + " to " + receiver)));
    }

    @Override
    public String displayName() {
        return "deliver object";
    }
}
