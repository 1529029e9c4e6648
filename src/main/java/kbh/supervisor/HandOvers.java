package kbh.supervisor;

import java.util.HashMap;
import java.util.Map;

/**
 * The hand-overs the robot waits at now, and their confirmations: the robot
 * controller thread opens a wait when it arrives at a hand-over and closes it
 * when it drives on; any thread (the console's {@code received ID}, the
 * server, a scenario's step observer) confirms. A confirmation counts only
 * while the robot waits for it, so one given too early is refused, not kept
 * for a later hand-over of the same request.
 */
final class HandOvers {
    /** Request id to whether its hand-over was confirmed, for the hand-overs open now. */
    private final Map<Long, Boolean> open = new HashMap<>();

    /** The robot waits at this request's hand-over from now (controller thread). */
    synchronized void open(long requestId) {
        open.put(requestId, false);
    }

    /** @return true when this request's hand-over is open and confirmed */
    synchronized boolean confirmed(long requestId) {
        return open.getOrDefault(requestId, false);
    }

    /**
     * Confirms the hand-over if the robot waits for it and it was not confirmed before.
     *
     * @param announce run before the waiting robot can see the confirmation, so that the timeline says it first
     * @return true when it was confirmed now
     */
    synchronized boolean confirm(long requestId, Runnable announce) {
        if (!Boolean.FALSE.equals(open.get(requestId))) {
            return false;
        }
        announce.run();
        open.put(requestId, true);
        return true;
    }

    /** The robot drives on: no hand-over is open any more (controller thread). */
    synchronized void closeAll() {
        open.clear();
    }
}
