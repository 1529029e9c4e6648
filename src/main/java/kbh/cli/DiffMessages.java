package kbh.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import java.util.List;
import java.util.Map;
import kbh.planner.hospital.ServiceRequest;
import kbh.planner.office.DeliveryObject;
import kbh.util.JsonOutput;

/**
 * The lines {@code kbh diff} and its two planner children ({@code kbh diff-planner}) exchange, one JSON object a
 * line: the child says what its folder knows, the parent sends cases, the child answers each with its plan.
 */
final class DiffMessages {
    private DiffMessages() {
    }

    /**
     * What a folder knows that a case may name: the parent draws the cases from the union of both folders'.
     *
     * @param people the hospital's users (user/5) or the office's staff (person/6), by id
     * @param services the hospital's services (task_procedure_base:service/1); none for the office
     * @param places the hospital's locations (location/1); none for the office
     * @param categories the office's object categories (object_category/1); none for the hospital
     */
    record Knowledge(List<String> people, List<String> services, List<String> places, List<String> categories) {
    }

    /**
     * One set of requests to plan: the hospital's requests or the office's objects (the other list is empty).
     *
     * @param number from 1, as the report names it
     */
    record Case(int number, List<ServiceRequest> requests, List<DeliveryObject> objects) {
    }

    /**
     * A folder's plan of one case, in the terms the two folders are compared in.
     *
     * @param order the requests (hospital: ids) or receivers (office) in the order the plan serves them
     * @param refused what the folder refuses, with its reason: request id to text (hospital), or "request" to
     *     the refusal of the whole set (office)
     * @param visits where the plan goes: each planned request's location ids in id order (hospital), each visit
     *     "Room R (persons)" in plan order (office)
     * @param why the Policy-Base's explanation of the plan (HospitalPlanner.explanation, OfficePlanner.explain)
     * @param error why the folder gave no plan (its planner ran past --time-limit, a policy raised an error);
     *     null when it planned
     */
    record Answer(List<String> order, Map<String, String> refused, List<String> visits, List<String> why,
            String error) {
        static Answer failed(String error) {
            return new Answer(List.of(), Map.of(), List.of(), List.of(), error);
        }
    }

    /** @return the message as one JSON line */
    static String write(Object message) {
        return JsonOutput.line(message);
    }

    /**
     * @return the message of one JSON line
     * @throws IllegalArgumentException when the line is not such a message (a child that wrote something else)
     */
    static <T> T read(String line, Class<T> type) {
        try {
            return JsonOutput.MAPPER.readValue(line, type);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("not a " + type.getSimpleName().toLowerCase(java.util.Locale.ROOT)
                    + " line: " + kbh.util.Printable.inLine(line.length() > 80 ? line.substring(0, 80) + "..." : line));
        }
    }
}
