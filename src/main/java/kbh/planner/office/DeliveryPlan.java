package kbh.planner.office;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.annotation.JsonValue;
import java.util.List;

/**
 * The KB Planner's answer to a delivery request: the Strategic Planner's
 * order of persons and the Executive Planner's rooms, or why it was refused. As JSON
 * ({@code plan office --json}) a plan and a refusal are two shapes: {@code {"valid":true,"persons":[...],
 * "locations":[...],"visits":[{"room":8406,"persons":["ali"],"objects":[2]}],"notes":[...]}} (no
 * {@code notes} when there are none) and {@code {"valid":false,"reason":"...","confidential_receivers":[...]}}.
 *
 * @param valid true when the request may be processed
 * @param persons receivers in delivery order (empty when refused)
 * @param locations the thesis's delivery_location/1: each room once, in order of first visit
 * @param visits the executive plan the robot drives (delivery_visits/1): a room comes twice where the policies
 *     say so (a confidential receiver alone, urgent deliveries by seniority)
 * @param notes the Policy-Base's sentences on why a room is visited more than once (visit_notes/1)
 * @param reason why the request was refused (null when valid)
 * @param confidentialReceivers the distinct receivers of confidential objects
 */
public record DeliveryPlan(boolean valid, List<String> persons, List<Long> locations, List<Visit> visits,
        List<String> notes, String reason, List<String> confidentialReceivers) {

    /** @return a refusal */
    public static DeliveryPlan refused(String reason, List<String> confidentialReceivers) {
        return new DeliveryPlan(false, List.of(), List.of(), List.of(), List.of(), reason, confidentialReceivers);
    }

    /** @return the visits as "Room 8408 (lee), Room 8406 (ali), Room 8410 (park, smith)" */
    public String visitsText() {
        List<String> parts = new java.util.ArrayList<>();
        for (Visit v : visits) {
            parts.add("Room " + v.room() + " (" + String.join(", ", v.persons()) + ")");
        }
        return String.join(", ", parts);
    }

    /** @return the plan in the thesis's wording (section 5.2.4) */
    public String thesisText() {
        if (!valid) {
            if (confidentialReceivers.size() > 1) {
                return "Error in your delivery request!\nToo many confidential receivers: "
                        + prologList(confidentialReceivers) + "\nPlease select only one receiver for your request.";
            }
            return "Error in your delivery request!\n" + reason;
        }
        return "I am going to process your request with this plan-\nPersons: " + prologList(persons)
                + "\nLocations: " + prologList(locations) + "\nVisits: " + visitsText()
                + notes.stream().map(n -> "\nWhy: " + n).collect(java.util.stream.Collectors.joining());
    }

    /** @return what Jackson writes for this plan: the plan's shape or the refusal's */
    @JsonValue
    Object json() {
        return valid ? new Planned(persons, locations, visits, notes) : new Refused(reason, confidentialReceivers);
    }

    @JsonPropertyOrder({"valid", "persons", "locations", "visits", "notes"})
    private record Planned(List<String> persons, List<Long> locations, List<Visit> visits,
            @JsonInclude(JsonInclude.Include.NON_EMPTY) List<String> notes) {
        @JsonProperty("valid")
        boolean valid() {
            return true;
        }
    }

    @JsonPropertyOrder({"valid", "reason", "confidential_receivers"})
    private record Refused(String reason, @JsonProperty("confidential_receivers") List<String> confidentialReceivers) {
        @JsonProperty("valid")
        boolean valid() {
            return false;
        }
    }

    private static String prologList(List<?> items) {
        return items.toString().replace(" ", "");
    }
}
