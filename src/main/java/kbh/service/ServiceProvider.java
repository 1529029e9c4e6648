package kbh.service;

import java.util.List;

/**
 * The Service Provider (Fig. 5.3.3-1): makes the executive service of an
 * accepted request. Which services exist, their is-a parents and their tasks
 * is the Task-Procedure Base's knowledge; Java only has a class for each
 * kind of service the thesis designed, and a service a knowledge-base
 * administrator adds runs as the nearest of them along its is-a chain
 * (fetchLinen is-a deliverObject runs as a {@link DeliverObject}), or as a
 * plain sequence of change-location tasks.
 */
public final class ServiceProvider {
    private ServiceProvider() {
    }

    /**
     * @param isA the service and its is-a ancestors, nearest first, from the Task-Procedure Base
     * @param tasks the service's task procedure for this request
     * @return the service
     */
    public static Service make(Service.Spec spec, List<String> isA, List<ChangeLocation> tasks) {
        for (String kind : isA) {
            // The thesis's service classes (Fig. 5.3.3-1), bound by the names of the Task-Procedure Base.
            switch (kind) {
                case "deliverMedicine":
                    return new DeliverMedicine(spec, tasks);
                case "deliverObject":
                    return new DeliverObject(spec, tasks);
                case "guidePatient":
                    return new GuidePatient(spec, tasks);
                case "provideInfo":
                    return new ProvideInfo(spec, tasks);
                default:
                    break;
            }
        }
        return new Service(spec, tasks);
    }
}
