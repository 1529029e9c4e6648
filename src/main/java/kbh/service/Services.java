package kbh.service;

import java.util.List;
import kbh.planner.hospital.ServiceRequest;

/** Makes the executive service that carries out a hospital service request. */
public final class Services {
    /** The service names a request may carry, as in service_request/6. */
    public static final List<String> NAMES = List.of("guidePatient", "deliverMedicine", "provideInfo", "deliverObject");

    private Services() {
    }

    /**
     * @return the service for a request
     * @throws IllegalArgumentException for a service name KBH does not provide
     */
    public static Service of(ServiceRequest r) {
        return switch (r.service()) {
            case "guidePatient" -> new GuidePatient(r.id(), r.requestedBy(), r.requestedFor(), r.from(), r.to());
            case "deliverMedicine" -> new DeliverMedicine(r.id(), r.requestedBy(), r.requestedFor(), r.from(), r.to());
            case "provideInfo" -> new ProvideInfo(r.id(), r.requestedBy(), r.requestedFor(), r.from(), r.to());
            case "deliverObject" -> new DeliverObject(r.id(), r.requestedBy(), r.requestedFor(), r.from(), r.to(),
                    "object");
            default -> throw new IllegalArgumentException("unknown service '" + r.service() + "': KBH provides "
                    + String.join(", ", NAMES));
        };
    }
}
