package kbh.supervisor;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;

/**
 * The Executive Supervisor's service request manager: every request it
 * accepted, and what became of it, as one lifecycle with the states a client
 * sees (accepted, scheduled, in service, then completed, failed or cancelled;
 * or refused), one method per transition. A request is outstanding until it
 * ends; outstanding requests are exactly the dynamic EDB the planner plans.
 * Thread-safe: anyone reads it, only the supervisor writes it (the writers
 * are package-private); every transition goes to the listeners (the server's
 * journal records them, and derives nothing).
 */
public final class RequestManager {
    /** The state of a request: three while it is outstanding, four once it has ended. */
    public enum Status {
        /** Taken by the door, not yet in a plan that was shown or set off. */
        ACCEPTED,
        /** In a plan that was shown (Schedule) or set off (Start). */
        SCHEDULED,
        /** The robot works on it: its service started, a leg or a task for it. */
        IN_SERVICE,
        COMPLETED, FAILED, CANCELLED, REFUSED;

        /** @return true while the request is still to be served */
        public boolean outstanding() {
            return this == ACCEPTED || this == SCHEDULED || this == IN_SERVICE;
        }

        /** @return the word a client reads: accepted, scheduled, in_service, completed, ... */
        public String word() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    /** A request with its status and, when it ended without service, why. */
    public record Entry(Request request, Status status, String reason) {
    }

    /** A snapshot of every request and its state, in arrival order: what the supervisor hands out. */
    public record View(List<Entry> all) {
        public View {
            all = List.copyOf(all);
        }

        /** @return the outstanding requests, in arrival order */
        public List<Request> outstanding() {
            return all.stream().filter(e -> e.status().outstanding()).map(Entry::request).toList();
        }

        /** @return the request with this id, or null */
        public Request get(long id) {
            Entry e = entry(id);
            return e == null ? null : e.request();
        }

        /** @return the request with this id and its state, or null */
        public Entry entry(long id) {
            return all.stream().filter(e -> e.request().id() == id).findFirst().orElse(null);
        }

        /** @return true when the request is still to be served */
        public boolean isOutstanding(long id) {
            Entry e = entry(id);
            return e != null && e.status().outstanding();
        }
    }

    private final Map<Long, Entry> entries = new LinkedHashMap<>();
    private final List<Consumer<Entry>> listeners = new ArrayList<>();
    private long nextId = 1;

    /**
     * Calls the listener on the planner thread, under this manager's lock, each time a request is accepted,
     * refused or ends (completed, failed, cancelled): a journal that writes it down before the request's
     * acknowledgement is sent. A listener that throws on an acceptance or a cancel undoes it: the exception goes
     * to whoever asked, and the request is as it was.
     */
    synchronized void onChange(Consumer<Entry> listener) {
        listeners.add(listener);
    }

    /** The first id given from now on is at least this (a server numbering after the ids of its journal). */
    synchronized void numberFrom(long first) {
        nextId = Math.max(nextId, first);
    }

    private void changed(long id) {
        Entry e = entries.get(id);
        for (Consumer<Entry> l : listeners) {
            l.accept(e);
        }
    }

    /** @return the id the next request recorded gets, first come first served (recording it takes the id) */
    public synchronized long nextId() {
        return nextId;
    }

    /** Records an accepted request as outstanding. */
    synchronized void accept(Request r) {
        if (entries.containsKey(r.id())) {
            throw new IllegalArgumentException("request " + r.id() + " was already accepted");
        }
        entries.put(r.id(), new Entry(r, Status.ACCEPTED, null));
        nextId = Math.max(nextId, r.id() + 1);
        try {
            changed(r.id());
        } catch (RuntimeException e) {
            // The journal could not write it down (a full disk): a request not committed is not accepted.
            entries.remove(r.id());
            throw e;
        }
    }

    /** Records a request the policies refused, so it is reported and never planned. */
    synchronized void refuse(Request r, String reason) {
        entries.put(r.id(), new Entry(r, Status.REFUSED, reason));
        nextId = Math.max(nextId, r.id() + 1);
        changed(r.id());
    }

    /** Notes on an outstanding request what happened to it (re-scheduled for the next round, and why). */
    synchronized void note(long id, String reason) {
        Entry e = entries.get(id);
        if (e != null && e.status().outstanding()) {
            entries.put(id, new Entry(e.request(), e.status(), reason));
        }
    }

    /** The accepted requests of a plan that was shown or set off are scheduled from now on. */
    synchronized void scheduled(java.util.Collection<Long> ids) {
        for (long id : ids) {
            advance(id, Status.ACCEPTED, Status.SCHEDULED);
        }
    }

    /** The robot works on the request (its service started, a leg or a task for it): it is in service. */
    synchronized void inService(long id) {
        advance(id, Status.ACCEPTED, Status.IN_SERVICE);
        advance(id, Status.SCHEDULED, Status.IN_SERVICE);
    }

    /** States only move forwards: a request in service that is planned again stays in service. */
    private void advance(long id, Status from, Status to) {
        Entry e = entries.get(id);
        if (e != null && e.status() == from) {
            entries.put(id, new Entry(e.request(), to, e.reason()));
            changed(id);
        }
    }

    /** Marks an outstanding request completed. */
    synchronized void complete(long id, String note) {
        end(id, Status.COMPLETED, note);
    }

    /** Marks an outstanding request failed, with the reason reported to people. */
    synchronized void fail(long id, String reason) {
        end(id, Status.FAILED, reason);
    }

    /**
     * Cancels a request wherever it is (queued or being served): it leaves the plan.
     *
     * @return false when it was not outstanding
     */
    synchronized boolean cancel(long id, String by) {
        Entry e = entries.get(id);
        if (e == null || !e.status().outstanding()) {
            return false;
        }
        entries.put(id, new Entry(e.request(), Status.CANCELLED, "cancelled by " + by));
        try {
            changed(id);
        } catch (RuntimeException x) {
            entries.put(id, e); // not written down, not done: the request is served as before
            throw x;
        }
        return true;
    }

    private void end(long id, Status status, String reason) {
        Entry e = entries.get(id);
        if (e == null || !e.status().outstanding()) {
            throw new IllegalStateException("request " + id + " is not outstanding, cannot mark it " + status);
        }
        entries.put(id, new Entry(e.request(), status, reason));
        changed(id);
    }

    /** @return true when the request is still to be served */
    public synchronized boolean isOutstanding(long id) {
        Entry e = entries.get(id);
        return e != null && e.status().outstanding();
    }

    /** @return the outstanding requests, in arrival order */
    public synchronized List<Request> outstanding() {
        List<Request> out = new ArrayList<>();
        for (Entry e : entries.values()) {
            if (e.status().outstanding()) {
                out.add(e.request());
            }
        }
        return out;
    }

    /** @return the request with this id, or null */
    public synchronized Request get(long id) {
        Entry e = entries.get(id);
        return e == null ? null : e.request();
    }

    /** @return a snapshot of every request and its state */
    public synchronized View view() {
        return new View(new ArrayList<>(entries.values()));
    }

    /** @return every request ever seen, in arrival order */
    public synchronized List<Entry> all() {
        return new ArrayList<>(entries.values());
    }
}
