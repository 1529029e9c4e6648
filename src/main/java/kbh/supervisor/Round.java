package kbh.supervisor;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import kbh.service.TaskRef;
import kbh.service.Visit;

/**
 * A round under way, where the setting plans rounds (the office, section
 * 5.2): the requests that went out together, the visits left, and what the
 * round achieved, for the report at the start point. Owned by the planner
 * thread; nobody else touches it.
 */
final class Round {
    private final Deque<Visit> visits = new ArrayDeque<>();
    private final Set<Long> requests = new LinkedHashSet<>();
    private int done;
    private int rescheduled;

    /** @return true while requests are out on the round */
    boolean isOut() {
        return !requests.isEmpty();
    }

    /** @return the requests out on the round, in plan order */
    Set<Long> requests() {
        return requests;
    }

    /** @return the visits left, in order */
    List<Visit> visits() {
        return List.copyOf(visits);
    }

    /** The round sets off with these requests and visits. */
    void begin(List<Long> order, List<Visit> planned) {
        requests.addAll(order);
        visits.addAll(planned);
    }

    /** The robot made this visit: it leaves the round. */
    void visited(Visit v) {
        if (v.equals(visits.peekFirst())) {
            visits.pollFirst();
        }
    }

    /** retry_after_remaining: the task is tried once more after the visits left. */
    void retryLater(Visit v, TaskRef t) {
        visits.addLast(new Visit(v.place(), List.of(new TaskRef(t.requestId(), t.task(), t.attempt() + 1)), true));
    }

    /** A request of the round was completed. */
    void completed() {
        done++;
    }

    /**
     * abort_and_return, or a shut-down: what is left waits for the next round, and its record says why.
     *
     * @return the requests called back
     */
    int callOff(RequestManager records, String why) {
        int n = 0;
        for (long id : requests) {
            if (records.isOutstanding(id)) {
                records.note(id, "re-scheduled for the next round (" + why + ")");
                n++;
            }
        }
        rescheduled += n;
        requests.clear();
        visits.clear();
        return n;
    }

    /** A cancelled request leaves the round, and every visit of it. */
    void withdraw(long id) {
        requests.remove(id);
        List<Visit> left = new ArrayList<>();
        for (Visit v : visits) {
            List<TaskRef> keep = v.tasks().stream().filter(t -> t.requestId() != id).toList();
            if (!keep.isEmpty()) {
                left.add(new Visit(v.place(), keep, v.again()));
            }
        }
        visits.clear();
        visits.addAll(left);
    }

    /** The robot is back at its start: the round is over. @return {completed, re-scheduled} */
    int[] end() {
        int[] counts = {done, rescheduled};
        done = 0;
        rescheduled = 0;
        requests.clear();
        visits.clear();
        return counts;
    }
}
