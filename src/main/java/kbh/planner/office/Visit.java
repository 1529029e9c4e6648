package kbh.planner.office;

import com.fasterxml.jackson.annotation.JsonProperty;
import java.util.List;

/**
 * One visit of the office executive plan (delivery_visits/1): the room the
 * robot goes to, the persons it serves there in plan order, and their objects.
 */
public record Visit(long room, List<String> persons, @JsonProperty("objects") List<Long> objectIds) {
    public Visit {
        persons = List.copyOf(persons);
        objectIds = List.copyOf(objectIds);
    }
}
