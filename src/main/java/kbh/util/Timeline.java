package kbh.util;

import com.fasterxml.jackson.annotation.JsonIgnore;
import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;


/**
 * The event timeline of a run, stamped with simulated time (Table 5.3.4-1).
 * Thread-safe: the threads of the supervisor all write to it.
 */
public final class Timeline {
    /**
     * One event; as JSON (a {@code --json} line, the server's event stream)
     * {@code {"t":35.0,"clock":"00:00:35","kind":"request","request":1,"text":"..."}}, with no
     * {@code request} when it is about none.
     *
     * @param simMillis simulated time in milliseconds
     * @param kind what happened, e.g. plan, service_started (one of {@link EventKind})
     * @param text the sentence shown to people
     * @param requestId the request the event is about, or 0 when it is about none
     */
    @JsonPropertyOrder({"t", "clock", "kind", "request", "text"})
    public record Event(@JsonIgnore long simMillis, EventKind kind, String text,
            @JsonProperty("request") @JsonInclude(JsonInclude.Include.NON_DEFAULT) long requestId) {
        /** @return the simulated time in seconds */
        @JsonProperty("t")
        public double seconds() {
            return simMillis / 1000.0;
        }

        /** @return the simulated clock as hh:mm:ss */
        @JsonProperty("clock")
        public String clock() {
            return Timeline.clock(simMillis);
        }
    }

    private final List<Event> events = new ArrayList<>();
    private final List<Consumer<Event>> listeners = new ArrayList<>();

    /** Adds a listener called, under the timeline's lock, for every new event. */
    public synchronized void onEvent(Consumer<Event> listener) {
        listeners.add(listener);
    }

    /** Records an event about no request in particular. */
    public Event add(long simMillis, EventKind kind, String text) {
        return add(simMillis, kind, text, 0);
    }

    /** Records an event about one request. */
    public synchronized Event add(long simMillis, EventKind kind, String text, long requestId) {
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
