package kbh.scenario;

import java.util.List;

/**
 * One scripted action of a scenario, done at a simulated time: what a person
 * would do at the HRI Panel or the Executive Supervisor front-end.
 *
 * @param millis simulated time in milliseconds
 * @param verb request, object, schedule, reschedule, start, brake, release, cancel, stop, why, arrive, leave
 * @param args the words after the verb
 * @param where file:line, for messages
 */
public record ScenarioAction(long millis, String verb, List<String> args, String where) {
}
