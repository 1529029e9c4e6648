package kbh.cli;

import java.util.List;
import java.util.Map;
import java.util.function.Function;
import java.util.stream.Collectors;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;

/** Writes a hospital schedule in the wording of the thesis's Executive Supervisor front-end (Fig. 5.3.4-7). */
final class HospitalPlanText {
    private HospitalPlanText() {
    }

    static String of(HospitalPlanner planner, ServicePlan plan) {
        Map<Long, ServiceRequest> byId = planner.requests().stream()
                .collect(Collectors.toMap(ServiceRequest::id, Function.identity()));
        StringBuilder b = new StringBuilder();
        for (String r : plan.refused()) {
            b.append("Refused request ").append(r).append('\n');
        }
        if (plan.requests().isEmpty()) {
            return b.append("No request to schedule.\n").toString();
        }
        b.append("I am going to process your requests with this plan-\n");
        int n = 1;
        for (long id : plan.requests()) {
            ServiceRequest r = byId.get(id);
            b.append("Schedule # ").append(n++).append(": request ").append(id).append(" (").append(r.service())
                    .append(" by ").append(r.requestedBy()).append(" for ").append(r.requestedFor())
                    .append("): move from < ").append(r.from()).append(" > to < ").append(r.to()).append(" >\n");
        }
        b.append("Requests: ").append(list(plan.requests())).append('\n');
        b.append("Locations: ").append(list(plan.locations())).append('\n');
        return b.toString();
    }

    private static String list(List<Long> items) {
        return items.toString().replace(" ", "");
    }
}
