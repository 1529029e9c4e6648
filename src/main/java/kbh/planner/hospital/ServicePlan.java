package kbh.planner.hospital;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import java.util.List;

/**
 * The KB Planner's hospital schedule: request ids in service order (user
 * priority, first come first served within a rank) and the location ids the
 * robot visits, From then To for each request. As JSON ({@code plan hospital --json}):
 * {@code {"valid":false,"requests":[3,1],"locations":[102,111,109,110],"refused":["2: ..."]}}, with no
 * {@code refused} when none was.
 *
 * @param requests request ids in service order
 * @param locations location ids, two per request
 * @param refused requests the Policy-Base refused, each "id: reason"
 */
@JsonPropertyOrder({"valid", "requests", "locations", "refused"})
public record ServicePlan(List<Long> requests, List<Long> locations,
        @JsonInclude(JsonInclude.Include.NON_EMPTY) List<String> refused) {

    /** @return true when the Policy-Base refused none of the requests */
    @JsonProperty("valid")
    public boolean valid() {
        return refused.isEmpty();
    }
}
