package kbh.planner.office;

import java.util.List;
import kbh.util.Json;

/**
 * The KB Planner's answer to a delivery request: the Strategic Planner's
 * order of persons and the Executive Planner's rooms, or why it was refused.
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

    /** @return the plan as one JSON object */
    public String toJson() {
        if (!valid) {
            return "{\"valid\":false,\"reason\":" + Json.string(reason) + ",\"confidential_receivers\":"
                    + Json.strings(confidentialReceivers) + "}";
        }
        List<String> vs = new java.util.ArrayList<>();
        for (Visit v : visits) {
            vs.add("{\"room\":" + v.room() + ",\"persons\":" + Json.strings(v.persons()) + ",\"objects\":"
                    + Json.numbers(v.objectIds()) + "}");
        }
        return "{\"valid\":true,\"persons\":" + Json.strings(persons) + ",\"locations\":" + Json.numbers(locations)
                + ",\"visits\":[" + String.join(",", vs) + "]" + (notes.isEmpty() ? "" : ",\"notes\":"
                + Json.strings(notes)) + "}";
    }

    private static String prologList(List<?> items) {
        return items.toString().replace(" ", "");
    }
}
