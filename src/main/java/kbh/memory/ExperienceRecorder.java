package kbh.memory;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Writes the experiences of a shift as they happen: the Service Coordinator and the Executive Supervisor report
 * each leg, hand-over, brake, cancellation and re-plan here, and when a service ends its experience goes to the
 * Short-Term Memory. Thread-safe: the robot controller thread reports legs and hand-overs, the planner thread
 * intake, cancels and re-plans, the brake thread brakes.
 */
public final class ExperienceRecorder {
    private final ShortTermMemory stm;
    /** The experiences still open, by request id (sorted: the same run archives in the same order). */
    private final Map<Long, Draft> open = new TreeMap<>();

    ExperienceRecorder(ShortTermMemory stm) {
        this.stm = stm;
    }

    /** A request was accepted: its experience opens. */
    public synchronized void opened(long requestId, String service, String requestedBy, String requestedFor,
            long simMs) {
        open.put(requestId, new Draft(requestId, service, requestedBy, requestedFor, simMs));
    }

    /** The robot drove a leg for these requests (an office visit serves several). */
    public synchronized void leg(Collection<Long> requestIds, Experience.Leg leg) {
        for (long id : requestIds) {
            Draft d = open.get(id);
            if (d != null) {
                d.legs.add(leg);
            }
        }
    }

    /** The robot tried to hand something over for a request (or to meet the person). */
    public synchronized void handOver(long requestId, String receiver, boolean present, long simMs) {
        Draft d = open.get(requestId);
        if (d != null) {
            d.handOvers.add(new Experience.HandOver(receiver, present, simMs));
        }
    }

    /** The robot was braked: every open experience notes it. */
    public synchronized void braked(String reason, long simMs) {
        open.values().forEach(d -> d.brakes.add(new Experience.Note(simMs, reason)));
    }

    /** The plan was made again: every open experience notes why. */
    public synchronized void replanned(String why, long simMs) {
        open.values().forEach(d -> d.replans.add(new Experience.Note(simMs, why)));
    }

    /** A request was withdrawn: its experience ends, cancelled. */
    public synchronized void cancelled(long requestId, String by, long simMs) {
        Draft d = open.get(requestId);
        if (d != null) {
            d.cancellations.add(new Experience.Note(simMs, by));
            end(requestId, "cancelled", by, simMs);
        }
    }

    /**
     * A service ended.
     *
     * @param outcome completed or failed
     * @param reason why it failed, or null
     */
    public synchronized void ended(long requestId, String outcome, String reason, long simMs) {
        end(requestId, outcome, reason, simMs);
    }

    /** The shift ends: what is still open goes to memory as outstanding. */
    public synchronized void shiftEnded(long simMs) {
        for (long id : new ArrayList<>(open.keySet())) {
            end(id, "outstanding", null, simMs);
        }
    }

    private void end(long requestId, String outcome, String reason, long simMs) {
        Draft d = open.remove(requestId);
        if (d != null) {
            stm.remember(new Experience(stm.shift(), d.requestId, d.service, d.requestedBy, d.requestedFor, outcome,
                    reason, d.startMs, simMs, d.legs, d.handOvers, d.brakes, d.cancellations, d.replans));
        }
    }

    private static final class Draft {
        final long requestId;
        final String service;
        final String requestedBy;
        final String requestedFor;
        final long startMs;
        final List<Experience.Leg> legs = new ArrayList<>();
        final List<Experience.HandOver> handOvers = new ArrayList<>();
        final List<Experience.Note> brakes = new ArrayList<>();
        final List<Experience.Note> cancellations = new ArrayList<>();
        final List<Experience.Note> replans = new ArrayList<>();

        Draft(long requestId, String service, String requestedBy, String requestedFor, long startMs) {
            this.requestId = requestId;
            this.service = service;
            this.requestedBy = requestedBy;
            this.requestedFor = requestedFor;
            this.startMs = startMs;
        }
    }
}
