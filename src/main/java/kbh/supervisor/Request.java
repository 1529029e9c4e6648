package kbh.supervisor;

/**
 * A service request the Executive Supervisor took in, in every setting:
 * who asked for which service, for whom, from where to where, and for a
 * delivery what is carried. The setting turns it into its own EDB facts.
 *
 * @param id the request id, given at intake (first come, first served)
 * @param service the service's name in the Task-Procedure Base
 * @param requestedBy the requesting user
 * @param requestedFor whom the service is for
 * @param from where the service begins (a place name)
 * @param to where it ends (a place name)
 * @param item what is carried, for an office delivery; null otherwise
 */
public record Request(long id, String service, String requestedBy, String requestedFor, String from, String to,
        Item item) {
    /**
     * An object to deliver (the office's object/5 without its id and receiver).
     *
     * @param category e.g. Mail, Fax, Notes
     */
    public record Item(String category, boolean confidential, boolean urgent) {
    }
}
