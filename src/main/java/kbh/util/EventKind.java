package kbh.util;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonValue;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The kinds of the timeline's events: the one list of them. The timeline, the journal, the event stream, the
 * consoles and the web panel read these, and the access policy's public_event/1 names them (checked when the
 * policy loads), so a kind renamed here is renamed everywhere or refused. As JSON and in the database a kind is
 * its word ("service_started").
 */
public enum EventKind {
    ACTIVATED, START, STOPPED, TIME_LIMIT, SHUTDOWN, RESTARTED, FAULT, BRAKED, RELEASED, PLANNER_ERROR,
    REQUEST, REFUSED, CANCELLED, PLAN, WHY, ATTENDANCE, PREEMPTED,
    SERVICE_STARTED, SERVICE_INTERRUPTED, SERVICE_RESUMED, SERVICE_COMPLETED, SERVICE_FAILED,
    LEG, ARRIVED, NAV_FAILED, TASK, DELIVERED, NOT_DELIVERED, NOT_MET,
    HANDOVER_WAIT, HANDOVER_CONFIRMED, HANDOVER_TIMEOUT, HANDOVER_FAILED, CANCELLATION_PROCEDURE, CANCELLATION_DONE,
    BACK_AT_START, ASSIGNED, HANDED_ON;

    /** Kinds that end a request's life as a client sees it. */
    private static final List<EventKind> FINAL = List.of(SERVICE_COMPLETED, SERVICE_FAILED, CANCELLED, REFUSED);

    /** @return the kind's word, e.g. "service_started" */
    @JsonValue
    public String word() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** @return true when an event of this kind ends its request's life on a panel (completed, failed, cancelled, refused) */
    public boolean endsTheRequest() {
        return FINAL.contains(this);
    }

    /** @return true when the robot is working for the request (a service started, a leg, a task, an arrival) */
    public boolean work() {
        return this == SERVICE_STARTED || this == LEG || this == TASK || this == ARRIVED;
    }

    /**
     * @return the kind a word names
     * @throws IllegalArgumentException naming the kinds there are, for a word that names none
     */
    @JsonCreator
    public static EventKind of(String word) {
        for (EventKind k : values()) {
            if (k.word().equals(word)) {
                return k;
            }
        }
        throw new IllegalArgumentException("no event kind '" + word + "'; the kinds are " + String.join(", ",
                Arrays.stream(values()).map(EventKind::word).toList()));
    }

    @Override
    public String toString() {
        return word();
    }
}
