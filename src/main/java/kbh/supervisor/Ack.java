package kbh.supervisor;

import kbh.service.ExecutivePlan;

/**
 * The Executive Supervisor's answer to a request: accepted with its id and
 * the plan that now holds it, or refused with the Policy-Base's reason.
 */
public record Ack(boolean accepted, long requestId, String message, ExecutivePlan plan) {
    static Ack refused(long id, String why, ExecutivePlan plan) {
        return new Ack(false, id, why, plan);
    }
}
