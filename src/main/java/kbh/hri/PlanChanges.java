package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import kbh.util.Timeline;

/**
 * Remembers the last change of the plan in force, for {@code why}: when it
 * came, what came with it (a request that arrived, one cancelled) and the
 * order before and after. Fed with the timeline's events as they happen, so
 * it says what the Executive Supervisor did, not what a console guessed.
 */
final class PlanChanges {
    /** The last arrival or cancel since the plan was last shown: what the next plan answers. */
    private Timeline.Event lastCause;
    private List<Long> order = List.of();
    private List<Long> orderBeforeCause = List.of();
    private String lastChange;

    /** @param now the order of the plan in force once the event has happened */
    synchronized void event(Timeline.Event e, List<Long> now) {
        switch (e.kind()) {
            case REQUEST, CANCELLED -> {
                lastCause = e;
                // An arrival is on the timeline before its plan takes force: this is the order it changes.
                orderBeforeCause = List.copyOf(now);
            }
            case PLAN -> {
                List<Long> before = lastCause != null ? orderBeforeCause : order;
                // A first plan is no change: only a plan that replaces one is worth a line of why.
                if (!before.isEmpty() && !now.equals(before)) {
                    lastChange = describe(e, before, now);
                }
                order = List.copyOf(now);
                lastCause = null;
            }
            default -> { }
        }
    }

    /** @return "the plan last changed at 00:00:30: ..." or null when it never changed */
    synchronized String last() {
        return lastChange;
    }

    private String describe(Timeline.Event plan, List<Long> before, List<Long> after) {
        Timeline.Event cause = lastCause;
        String head = "the plan last changed at " + plan.clock() + ": ";
        if (cause != null && cause.kind() == kbh.util.EventKind.REQUEST && after.contains(cause.requestId())
                && !before.contains(cause.requestId())) {
            long id = cause.requestId();
            List<Long> overtaken = new ArrayList<>();
            for (Long b : before) {
                if (after.indexOf(b) > after.indexOf(id)) {
                    overtaken.add(b);
                }
            }
            return head + "request " + id + " arrived and the Policy-Base placed it " + (overtaken.isEmpty()
                    ? "last, after every request before it" : "before " + ids(overtaken))
                    + " (its line below says why)";
        }
        if (cause != null && cause.kind() == kbh.util.EventKind.CANCELLED) {
            return head + "request " + cause.requestId() + " was cancelled; the order is now " + ids(after);
        }
        return head + "the order went from " + (before.isEmpty() ? "nothing" : ids(before)) + " to "
                + (after.isEmpty() ? "nothing" : ids(after));
    }

    private static String ids(List<Long> ids) {
        List<String> out = new ArrayList<>();
        for (Long id : ids) {
            out.add("request " + id);
        }
        return String.join(", ", out);
    }
}
