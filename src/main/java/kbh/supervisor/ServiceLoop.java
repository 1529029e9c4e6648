package kbh.supervisor;

import kbh.world.Place;

/**
 * What the robot controller thread carries out, the scenario's part of the
 * service executing phase: the hospital's Service Coordinator task by task,
 * or the office's delivery round. Called only on the robot controller thread.
 */
interface ServiceLoop {
    /**
     * Carries out the next piece of work, stepping the world through the Controller.
     *
     * @return false when there is nothing to do and the robot waits at its start
     */
    boolean runNext();

    /** @return what the robot is doing now, said to people */
    String activity();

    /** @return the place the robot is driving to now, or null when it is not driving */
    Place target();
}
