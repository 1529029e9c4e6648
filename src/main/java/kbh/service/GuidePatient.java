package kbh.service;

import java.util.List;

/** Guide patient: meet a patient at one place and lead them to another. */
public class GuidePatient extends Service {
    /** Creates the service's two change-location tasks. */
    public GuidePatient(long requestId, String requestedBy, String patient, String from, String to) {
        super(requestId, requestedBy, List.of(new ChangeLocation(from, "meet " + patient),
                new ChangeLocation(to, "guide " + patient + " here")));
    }

    @Override
    public String displayName() {
        return "guide patient";
    }
}
