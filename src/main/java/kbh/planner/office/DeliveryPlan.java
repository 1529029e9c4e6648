package kbh.planner.office;

import java.util.List;
import kbh.util.Json;

/**
 * The KB Planner's answer to a delivery request: the Strategic Planner's
 * order of persons and the Executive Planner's rooms, or why it was refused.
 *
 * @param valid true when the request may be processed
 * @param persons receivers in delivery order (empty when refused)
 * @param locations rooms in visiting order, one visit per room
 * @param reason why the request was refused (null when valid)
 * @param confidentialReceivers the distinct receivers of confidential objects
 */
public record DeliveryPlan(boolean valid, List<String> persons, List<Long> locations, String reason,
        List<String> confidentialReceivers) {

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
                + "\nLocations: " + prologList(locations);
    }

    /** @return the plan as one JSON object */
    public String toJson() {
        if (!valid) {
            return "{\"valid\":false,\"reason\":" + Json.string(reason) + ",\"confidential_receivers\":"
                    + Json.strings(confidentialReceivers) + "}";
        }
        return "{\"valid\":true,\"persons\":" + Json.strings(persons) + ",\"locations\":" + Json.numbers(locations) + "}";
    }

    private static String prologList(List<?> items) {
        return items.toString().replace(" ", "");
    }
}
