package kbh.supervisor;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;

/**
 * The Executive Supervisor's service request manager: every request it
 * accepted, and what became of it. A request is outstanding until it is
 * completed, failed with a reason, or cancelled; outstanding requests are
 * exactly the dynamic EDB the planner plans. Thread-safe: anyone reads it, only
 * the supervisor's planner thread writes it (the writers are package-private).
 */
public final class RequestManager {
    /** What became of a request. */
    public enum Status { OUTSTANDING, COMPLETED, FAILED, CANCELLED, REFUSED }

    /** A request with its status and, when it ended without service, why. */
    public record Entry(Request request, Status status, String reason) {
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
    public synchronized void onChange(Consumer<Entry> listener) {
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
        entries.put(r.id(), new Entry(r, Status.OUTSTANDING, null));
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
        if (e != null && e.status() == Status.OUTSTANDING) {
            entries.put(id, new Entry(e.request(), Status.OUTSTANDING, reason));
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
        if (e == null || e.status() != Status.OUTSTANDING) {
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
        if (e == null || e.status() != Status.OUTSTANDING) {
            throw new IllegalStateException("request " + id + " is not outstanding, cannot mark it " + status);
        }
        entries.put(id, new Entry(e.request(), status, reason));
        changed(id);
    }

    /** @return true when the request is still to be served */
    public synchronized boolean isOutstanding(long id) {
        Entry e = entries.get(id);
        return e != null && e.status() == Status.OUTSTANDING;
    }

    /** @return the outstanding requests, in arrival order */
    public synchronized List<Request> outstanding() {
        List<Request> out = new ArrayList<>();
        for (Entry e : entries.values()) {
            if (e.status() == Status.OUTSTANDING) {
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

    /** @return every request ever seen, in arrival order */
    public synchronized List<Entry> all() {
        return new ArrayList<>(entries.values());
    }
}
