package kbh.supervisor;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import kbh.service.TaskRef;
import kbh.service.Visit;

/**
 * A round, where the setting plans rounds (the office, section 5.2): the
 * requests that went out together, the visits left, and what the round
 * achieved, for the report at the start point. The round is away from its
 * start until the robot is back there, even when nothing is left to serve.
 * Owned by the planner thread; nobody else touches it.
 */
final class Round {
    private final List<Visit> visits = new ArrayList<>();
    private final Set<Long> requests = new LinkedHashSet<>();
    private boolean away;
    /** Objects withdrawn while on board: the robot brings them back to the start. */
    private int broughtBack;
    private int done;
    private int rescheduled;

    /** @return true from the start of a round until the robot is back at its start point */
    boolean isAway() {
        return away;
    }

    /** @return the requests out on the round, in plan order */
    Set<Long> requests() {
        return requests;
    }

    /** @return the visits left, in order (some may serve only requests that ended meanwhile) */
    List<Visit> visits() {
        return List.copyOf(visits);
    }

    /** The round sets off with these requests and visits. */
    void begin(List<Long> order, List<Visit> planned) {
        away = true;
        requests.addAll(order);
        visits.addAll(planned);
    }

    /** The robot made this visit (or a copy of it that left out ended requests): it leaves the round. */
    void visited(Visit made) {
        for (int i = 0; i < visits.size(); i++) {
            if (visits.get(i).tasks().stream().anyMatch(made.tasks()::contains)) {
                visits.remove(i);
                return;
            }
        }
    }

    /**
     * retry_after_remaining: the task is tried once more after the visits left.
     *
     * @param limit the Policy-Base's retry limit
     * @return false when it was tried limit times already: it is given up
     */
    boolean retryLater(Visit v, TaskRef t, int limit) {
        if (t.attempt() >= limit) {
            return false;
        }
        return visits.add(new Visit(v.place(), List.of(new TaskRef(t.requestId(), t.task(), t.attempt() + 1)), true));
    }

    /** A request of the round was completed. */
    void completed() {
        done++;
    }

    /**
     * abort_and_return, or a shut-down: what is left waits for the next round, and its record says why. The
     * robot still has to come back before another round can start.
     */
    void callOff(RequestManager records, String why) {
        for (long id : requests) {
            if (records.isOutstanding(id)) {
                records.note(id, "re-scheduled for the next round (" + why + ")");
                rescheduled++;
            }
        }
        requests.clear();
        visits.clear();
    }

    /**
     * A cancelled request leaves the round; its tasks are skipped where they stand in a visit.
     *
     * @return true when its object is on board (the round is away)
     */
    boolean withdraw(long id) {
        return requests.remove(id) && away;
    }

    /** An object withdrawn on board rides back to the start with the robot, as the cancellation procedure says. */
    void bringBack() {
        broughtBack++;
    }

    /** The robot is back at its start: the round is over. @return {completed, re-scheduled, brought back} */
    int[] end() {
        int[] counts = {done, rescheduled, broughtBack};
        done = 0;
        rescheduled = 0;
        broughtBack = 0;
        away = false;
        requests.clear();
        visits.clear();
        return counts;
    }
}
