package kbh.service;

import java.util.List;
import kbh.planner.hospital.ServiceRequest;

/** The Executive Supervisor's side of the service loop: the plan in force and the request records. */
public interface ServicePlanSource {
    /** @return outstanding request ids in the order of the plan in force */
    List<Long> plannedOrder();

    /** @return the request with this id */
    ServiceRequest request(long id);

    /** Called when a service finished all its tasks. */
    void completed(long id);

    /** Called when a service could not be carried out. */
    void failed(long id, String reason);

    /** @return a person's role and name for messages, e.g. "nurse A. Mim" */
    String describeUser(String userId);
}
