package kbh.supervisor;

import java.util.EnumMap;
import java.util.Map;
import kbh.controller.Controller;
import kbh.service.Command;

/**
 * The Executive Supervisor's Behavior Coordinator (section 4.1): the one arbiter of the robot's resources. A
 * command runs only while it holds what it requires (the drive base), one at a time, ticked on the robot controller
 * thread until it ends; a request the Policy-Base lets come first interrupts the holder, which is told by whom. The
 * emergency stop overrides whoever holds the base.
 */
final class BehaviorCoordinator {
    private final Controller controller;
    private final Map<Command.Resource, Command> holders = new EnumMap<>(Command.Resource.class);
    /** The command being ticked, or null; robot controller thread. */
    private Command running;
    /** Who interrupted the command that holds the drive base, set on any thread, taken by the next tick. */
    private String interruptedBy;

    BehaviorCoordinator(Controller controller) {
        this.controller = controller;
    }

    /**
     * Starts a command, holding what it requires; {@link #tick} then runs it (robot controller thread).
     *
     * @throws IllegalStateException when a command runs already, or another holds a resource it requires
     */
    void start(Command c) {
        if (running != null) {
            throw new IllegalStateException("'" + running.name() + "' runs; '" + c.name() + "' must wait for it");
        }
        take(c);
        running = c;
        try {
            c.initialize();
        } catch (RuntimeException | Error e) {
            finish(c);
            throw e;
        }
    }

    /** @return what one tick of the running command did; DONE once it has ended (it is then told how) */
    Command.Tick tick() {
        Command c = running;
        if (c == null) {
            return Command.Tick.DONE;
        }
        Command.Tick t;
        try {
            t = c.execute();
        } catch (RuntimeException | Error e) {
            finish(c);
            throw e;
        }
        if (t == Command.Tick.DONE) {
            finish(c);
        }
        return t;
    }

    private void finish(Command c) {
        boolean interrupted = false;
        String by = null;
        if (c.requirements().contains(Command.Resource.DRIVE_BASE)) {
            synchronized (this) {
                by = interruptedBy;
                interrupted = by != null;
                interruptedBy = null;
            }
        }
        running = null;
        give(c);
        c.end(interrupted, by);
    }

    private synchronized void take(Command c) {
        for (Command.Resource r : c.requirements()) {
            Command holder = holders.get(r);
            if (holder != null) {
                throw new IllegalStateException("the " + r + " is held by '" + holder.name() + "'; '" + c.name()
                        + "' must wait for it");
            }
        }
        c.requirements().forEach(r -> holders.put(r, c));
    }

    private synchronized void give(Command c) {
        c.requirements().forEach(r -> holders.remove(r, c));
    }

    /**
     * Interrupts the command that holds the drive base (any thread): it ends at its next tick and learns by whom.
     * Asked as a leg is about to begin, the interruption is for that leg, which then ends at its first tick.
     */
    synchronized void interrupt(String by) {
        interruptedBy = by;
        controller.abort();
    }

    /** Forgets an interruption that came as the leg it was for had ended: it is not for the next one. */
    synchronized void forgetInterruption() {
        interruptedBy = null;
        controller.clearAbort();
    }

    /** @return what holds the drive base now, said to people, or null */
    synchronized String holder() {
        Command c = holders.get(Command.Resource.DRIVE_BASE);
        return c == null ? null : c.name();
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
