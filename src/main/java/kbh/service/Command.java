package kbh.service;

import java.util.Set;

/**
 * A piece of the robot's work, ticked on the robot controller thread once per physics step under the one arbiter,
 * the Behavior Coordinator (after WPILib's commands: initialize, execute, isFinished, end): a leg driven, a wait at a
 * place, a question to the planner thread whose answer is picked up on a later tick. A command declares the
 * resources it needs; the arbiter runs one command per resource and tells an interrupted one by whom.
 */
public interface Command {
    /** What a command may need for itself. */
    enum Resource {
        /** The wheels: one command drives or stands the robot at a time. */
        DRIVE_BASE
    }

    /** What one tick did. */
    enum Tick {
        /** The world took one physics step. */
        STEPPED,
        /**
         * No step: the command waits for an answer of the planner thread. Simulated time stands still meanwhile,
         * as the thesis's timeline has it (planning takes no simulated time), so the same scenario gives the same
         * timeline on any machine.
         */
        WAITING,
        /** The command has ended; no step was taken. */
        DONE
    }

    /** @return what the command does, said to people ("change location to Female Ward") */
    String name();

    /** @return the resources it holds while it runs */
    Set<Resource> requirements();

    /** Called once, before the first tick. */
    default void initialize() {
    }

    /** @return what this tick did */
    Tick execute();

    /**
     * Called once, after the last tick.
     *
     * @param interrupted true when the arbiter stopped it before it was done
     * @param by who stopped it, or null
     */
    default void end(boolean interrupted, String by) {
    }
}
