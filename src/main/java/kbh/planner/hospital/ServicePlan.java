package kbh.planner.hospital;

import java.util.List;
import kbh.util.Json;

/**
 * The KB Planner's hospital schedule: request ids in service order (user
 * priority, first come first served within a rank) and the location ids the
 * robot visits, From then To for each request.
 *
 * @param requests request ids in service order
 * @param locations location ids, two per request
 * @param refused requests the Policy-Base refused, each "id: reason"
 */
public record ServicePlan(List<Long> requests, List<Long> locations, List<String> refused) {

    /** @return the plan as one JSON object */
    public String toJson() {
        return "{\"valid\":" + (refused.isEmpty()) + ",\"requests\":" + Json.numbers(requests) + ",\"locations\":"
                + Json.numbers(locations) + (refused.isEmpty() ? "" : ",\"refused\":" + Json.strings(refused)) + "}";
    }
}
