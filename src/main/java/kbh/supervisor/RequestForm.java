package kbh.supervisor;

/**
 * A service request as a person fills it in on the HRI Panel (Fig. 5.3.4-3):
 * requested by, service type, for whom, from and to (the hospital), or the
 * object and its receiver (the office). It has no id yet; the Executive
 * Supervisor gives one when it accepts the request. Fields a setting fills in
 * itself (the office's from and to) may be null.
 *
 * @param id the request id the person's list gives it (the office's object ids), or 0 for the next free one
 */
public record RequestForm(long id, String requestedBy, String service, String requestedFor, String from, String to,
        Request.Item item) {
    /** A hospital form: no object, the next free id. */
    public RequestForm(String requestedBy, String service, String requestedFor, String from, String to) {
        this(0, requestedBy, service, requestedFor, from, to, null);
    }

    /** An office form: an object, the next free id. */
    public RequestForm(String requestedBy, String service, String requestedFor, Request.Item item) {
        this(0, requestedBy, service, requestedFor, null, null, item);
    }

    /** @return the first missing field of the three every setting needs, or null */
    public String missingField() {
        if (blank(requestedBy)) {
            return "requested by";
        }
        if (blank(service)) {
            return "service type";
        }
        if (blank(requestedFor)) {
            return "requested for";
        }
        return null;
    }

    static boolean blank(String s) {
        return s == null || s.isBlank();
    }
}
