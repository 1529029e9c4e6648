package kbh.supervisor;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The Executive Supervisor's state machine, one method per transition of
 * Fig. 5.3.3-3. An illegal transition is refused: it is logged and throws.
 * Shutting down from IN_SERVICE always passes through BRAKED, so the robot
 * is stopped before the system is off.
 */
public final class StateMachine {
    private static final Logger LOG = LoggerFactory.getLogger(StateMachine.class);

    private SupervisorState state = SupervisorState.IDLE;

    /** @return the current state */
    public synchronized SupervisorState state() {
        return state;
    }

    /** IDLE to IN_SERVICE: the supervisor is activated. */
    public synchronized void activate() {
        move(SupervisorState.IDLE, SupervisorState.IN_SERVICE, "activate");
    }

    /** IN_SERVICE to BRAKED: an emergency brake, an exception or a suspend request. */
    public synchronized void brake() {
        move(SupervisorState.IN_SERVICE, SupervisorState.BRAKED, "brake");
    }

    /** @return true when it moved IN_SERVICE to BRAKED; false when it was not in service (one atomic step) */
    public synchronized boolean brakeIfInService() {
        if (state != SupervisorState.IN_SERVICE) {
            return false;
        }
        brake();
        return true;
    }

    /** @return true when it moved BRAKED to IN_SERVICE; false when it was not braked (one atomic step) */
    public synchronized boolean resumeIfBraked() {
        if (state != SupervisorState.BRAKED) {
            return false;
        }
        resume();
        return true;
    }

    /** BRAKED to IN_SERVICE: the brake is released. */
    public synchronized void resume() {
        move(SupervisorState.BRAKED, SupervisorState.IN_SERVICE, "resume");
    }

    /** To IDLE, through BRAKED when in service. */
    public synchronized void shutdown() {
        if (state == SupervisorState.IN_SERVICE) {
            brake();
        }
        move(SupervisorState.BRAKED, SupervisorState.IDLE, "shut down");
    }

    private void move(SupervisorState from, SupervisorState to, String what) {
        if (state != from) {
            String msg = "cannot " + what + " when " + state + " (only from " + from + ")";
            LOG.warn("refused transition: {}", msg);
            throw new IllegalStateException(msg);
        }
        LOG.debug("{} -> {}", from, to);
        state = to;
        notifyAll();
    }
}
