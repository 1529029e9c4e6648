package kbh.util;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;


/**
 * The event timeline of a run, stamped with simulated time (Table 5.3.4-1).
 * Thread-safe: the threads of the supervisor all write to it.
 */
public final class Timeline {
    /**
     * One event.
     *
     * @param simMillis simulated time in milliseconds
     * @param kind a short machine-readable kind, e.g. "plan", "service_started"
     * @param text the sentence shown to people
     * @param requestId the request the event is about, or 0 when it is about none
     */
    public record Event(long simMillis, String kind, String text, long requestId) {
        /** @return the simulated clock as hh:mm:ss */
        public String clock() {
            return Timeline.clock(simMillis);
        }

        /** @return the event as one JSON line */
        public String toJson() {
            return "{\"t\":" + (simMillis / 1000.0) + ",\"clock\":" + Json.string(clock()) + ",\"kind\":"
                    + Json.string(kind) + (requestId == 0 ? "" : ",\"request\":" + requestId) + ",\"text\":"
                    + Json.string(text) + "}";
        }
    }

    private final List<Event> events = new ArrayList<>();
    private final List<Consumer<Event>> listeners = new ArrayList<>();

    /** Adds a listener called, under the timeline's lock, for every new event. */
    public synchronized void onEvent(Consumer<Event> listener) {
        listeners.add(listener);
    }

    /** Records an event about no request in particular. */
    public Event add(long simMillis, String kind, String text) {
        return add(simMillis, kind, text, 0);
    }

    /** Records an event about one request. */
    public synchronized Event add(long simMillis, String kind, String text, long requestId) {
        Event e = new Event(simMillis, kind, text, requestId);
        events.add(e);
        for (Consumer<Event> l : listeners) {
            l.accept(e);
        }
        return e;
    }

    /** @return a copy of the events so far */
    public synchronized List<Event> events() {
        return new ArrayList<>(events);
    }

    /** @return simulated time as hh:mm:ss */
    public static String clock(long simMillis) {
        long s = simMillis / 1000;
        return String.format("%02d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
    }
}
