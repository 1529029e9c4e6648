package kbh.service;

import java.util.List;

/**
 * One step of the executive plan: the robot changes location to one place
 * and carries out there the tasks of one or more services (the office serves
 * everyone of a room in one visit; a hospital visit holds one task).
 *
 * @param place the world's place, by name or id
 * @param tasks the tasks done on arrival, in order
 * @param again true for a return visit that a failure policy asked for
 */
public record Visit(String place, List<TaskRef> tasks, boolean again) {
    public Visit {
        if (tasks.isEmpty()) {
            throw new IllegalArgumentException("a visit to " + place + " with no task");
        }
        tasks = List.copyOf(tasks);
    }
}
