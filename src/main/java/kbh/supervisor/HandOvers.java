package kbh.supervisor;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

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
    private final Map<Long, Boolean> open = new ConcurrentHashMap<>();

    /** The robot waits at this request's hand-over from now (controller thread). */
    void open(long requestId) {
        open.put(requestId, false);
    }

    /** @return true when this request's hand-over is open and confirmed */
    boolean confirmed(long requestId) {
        return open.getOrDefault(requestId, false);
    }

    /** @return true when the robot waits for this request's hand-over and it was not confirmed before */
    boolean confirm(long requestId) {
        return open.replace(requestId, false, true);
    }

    /** The robot drives on: no hand-over is open any more (controller thread). */
    void closeAll() {
        open.clear();
    }
}
