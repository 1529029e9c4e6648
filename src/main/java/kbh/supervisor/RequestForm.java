package kbh.supervisor;

/**
 * A service request as a person fills it in on the HRI Panel (Fig. 5.3.4-3):
 * requested by, service type, target patient, from, to. It has no id yet;
 * the Executive Supervisor gives one when it accepts the request.
 */
public record RequestForm(String requestedBy, String service, String requestedFor, String from, String to) {
    /** @return the first missing field's name, or null when every field is filled in */
    public String missingField() {
        if (blank(requestedBy)) {
            return "requested by";
        }
        if (blank(service)) {
            return "service type";
        }
        if (blank(requestedFor)) {
            return "target patient";
        }
        if (blank(from)) {
            return "from";
        }
        if (blank(to)) {
            return "to";
        }
        return null;
    }

    private static boolean blank(String s) {
        return s == null || s.isBlank();
    }
}
