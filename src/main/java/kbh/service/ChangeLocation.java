package kbh.service;

/**
 * The "change location" task every service extends (Fig. 4.2-1): go to a
 * place, localize there, and do what the service needs on arrival. The
 * purpose comes from the Task-Procedure Base.
 *
 * @param place the symbolic place name, as in the Policy-Base and the world
 * @param purpose what the robot does on arrival, said to people
 */
public record ChangeLocation(String place, String purpose) {
}
