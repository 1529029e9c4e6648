package kbh.service;

/**
 * The "change location" task every service extends (Fig. 4.2-1): go to a
 * place, localize there, and do what the service needs on arrival. The
 * purpose comes from the Task-Procedure Base; whether something changes hands
 * there is the hand-over policy's answer, not the service class's.
 *
 * @param place the symbolic place name, as in the Policy-Base and the world
 * @param purpose what the robot does on arrival, said to people
 * @param handOverWith who takes or gives what the robot carries there (a hand-over, as the Policy-Base's
 *     hand-over policy names the task's kind), or null when nothing changes hands
 */
public record ChangeLocation(String place, String purpose, String handOverWith) {
    /** A task at which nothing changes hands. */
    public ChangeLocation(String place, String purpose) {
        this(place, purpose, null);
    }
}
