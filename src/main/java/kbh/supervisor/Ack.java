package kbh.supervisor;

import kbh.service.ExecutivePlan;

/**
 * The Executive Supervisor's answer to a request, the same whichever front-end brought it: accepted with its id
 * and the plan that now holds it, or refused with what kind of refusal it is, the sentence the person reads and
 * the name of the rule that decided (when a named rule did).
 *
 * @param rule for a refusal by a named rule of the access policy, e.g. "patients_ask_for_themselves"; else null
 */
public record Ack(boolean accepted, long requestId, String message, ExecutivePlan plan, Kind kind, String rule) {
    /** What became of a request at the door: an HTTP front-end maps it to a status code (201, 400, 403, 422). */
    public enum Kind {
        /** Taken: it has an id and the plan holds it. */
        ACCEPTED,
        /** The form misses a field or has one its setting does not take: nothing was decided. */
        MALFORMED,
        /** The access policy does not let the acting user do it. */
        ACCESS,
        /** The Policy-Base refuses the request itself (an unknown person, place, service; a duplicate...). */
        POLICY,
        /** The supervisor could not take it (shut down): nothing was decided about the request. */
        UNAVAILABLE,
        /** The acting user has as many requests outstanding as the access policy's max_outstanding/2 lets them. */
        QUOTA
    }

    public static Ack accepted(long id, String message, ExecutivePlan plan) {
        return new Ack(true, id, message, plan, Kind.ACCEPTED, null);
    }

    static Ack refused(long id, String why, ExecutivePlan plan) {
        return new Ack(false, id, why, plan, Kind.POLICY, null);
    }

    public static Ack refused(Kind kind, String why, String rule, ExecutivePlan plan) {
        return new Ack(false, 0, why, plan, kind, rule);
    }
}
