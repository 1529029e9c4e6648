package kbh.service;

import java.util.List;

/** Provide info: take notes or a letter at one place and give the information at another. */
public class ProvideInfo extends Service {
    /** Creates the service's two change-location tasks. */
    public ProvideInfo(long requestId, String requestedBy, String receiver, String from, String to) {
        super(requestId, requestedBy, List.of(new ChangeLocation(from, "take the notes of " + requestedBy),
                new ChangeLocation(to, "provide the information to " + receiver)));
    }

    @Override
    public String displayName() {
        return "provide info";
    }
}
