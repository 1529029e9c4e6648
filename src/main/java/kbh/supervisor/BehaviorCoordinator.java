package kbh.supervisor;

import java.util.function.Supplier;
import kbh.controller.Controller;

/**
 * The Executive Supervisor's Behavior Coordinator (section 4.1): the one
 * arbiter of the robot's actuator, the drive base. A behaviour (change
 * location, return to start) must hold the base to move it, and only one
 * holds it at a time; the emergency stop overrides whoever holds it.
 */
final class BehaviorCoordinator {
    private final Controller controller;
    private String holder;

    BehaviorCoordinator(Controller controller) {
        this.controller = controller;
    }

    /**
     * Runs a driving behaviour while it holds the base.
     *
     * @param behaviour what drives, said to people ("change location to Female Ward")
     * @param drive the behaviour itself, e.g. a Controller.goTo
     * @throws IllegalStateException when another behaviour holds the base: a wiring bug
     */
    <T> T drive(String behaviour, Supplier<T> drive) {
        synchronized (this) {
            if (holder != null) {
                throw new IllegalStateException("the drive base is held by '" + holder + "'; '" + behaviour
                        + "' must wait for it");
            }
            holder = behaviour;
        }
        try {
            return drive.get();
        } finally {
            synchronized (this) {
                holder = null;
            }
        }
    }

    /** @return the behaviour holding the base, or null */
    synchronized String holder() {
        return holder;
    }

    /** Emergency stop: overrides the holder; the drive is zero from the next physics step. */
    void emergencyStop() {
        controller.emergencyStop();
    }

    /** Lets the holder drive again. */
    void release() {
        controller.release();
    }
}
