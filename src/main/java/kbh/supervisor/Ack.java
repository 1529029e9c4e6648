package kbh.supervisor;

import kbh.planner.hospital.ServicePlan;

/**
 * The Executive Supervisor's answer to a request: accepted with its id and
 * the plan that now holds it, or refused with a reason naming what is wrong.
 */
public record Ack(boolean accepted, long requestId, String message, ServicePlan plan) {
    static Ack refused(long id, String why, ServicePlan plan) {
        return new Ack(false, id, why, plan);
    }
}
