package kbh.service;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import kbh.controller.Controller;
import kbh.controller.NavResult;
import kbh.planner.KBPlanner;
import kbh.planner.Terms;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.Person;
import kbh.supervisor.Timeline;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The office object-delivery service loop (section 5.2.1, service executing
 * phase): visit the planned rooms in order, deliver to everyone there in one
 * visit, and on a failed delivery do what the Policy-Base's
 * delivery_execution_policy says (abort and return for a confidential one,
 * retry an urgent one once after the rest, give up on a regular one). At the
 * end the robot returns to its start point and reports.
 */
public final class OfficeDeliveryMission {
    private final KBPlanner kb;
    private final Controller controller;
    private final WorldModel world;
    private final Timeline timeline;
    private final List<String> report = new ArrayList<>();
    /** Where the robot is driving now, or null; read by the HRI console's progress line. */
    private volatile Place target;

    /** Prepares a mission in the given world; policies are asked of kb. */
    public OfficeDeliveryMission(KBPlanner kb, Controller controller, WorldModel world, Timeline timeline) {
        this.kb = kb;
        this.controller = controller;
        this.world = world;
        this.timeline = timeline;
    }

    /** @return the place the robot is driving to now, or null (any thread) */
    public Place target() {
        return target;
    }

    /**
     * Carries out a valid plan.
     *
     * @param plan the KB Planner's plan
     * @param objects the objects of the request
     * @param persons the person database
     * @return one line per object: delivered, not delivered (why) or re-scheduled
     */
    public List<String> run(DeliveryPlan plan, List<DeliveryObject> objects, List<Person> persons) {
        Map<String, Person> byId = new LinkedHashMap<>();
        persons.forEach(p -> byId.put(p.id(), p));
        String startName = Terms.text(kb.once("delivery_execution_policy:service_start_point(S)").get("S"));
        Place start = place(startName);
        List<DeliveryObject> left = new ArrayList<>(objects);
        List<DeliveryObject> retry = new ArrayList<>();
        boolean aborted = false;
        for (long room : plan.locations()) {
            if (!visit(String.valueOf(room))) {
                aborted = true;
                break;
            }
            for (String person : plan.persons()) {
                if (byId.get(person).room() != room) {
                    continue;
                }
                for (DeliveryObject o : objectsOf(left, person)) {
                    String action = deliver(o, 1);
                    left.remove(o);
                    if (action.equals("abort_and_return")) {
                        aborted = true;
                        break;
                    }
                    if (action.equals("retry_after_remaining")) {
                        retry.add(o);
                    }
                }
                if (aborted) {
                    break;
                }
            }
            if (aborted) {
                break;
            }
        }
        if (!aborted) {
            for (DeliveryObject o : retry) {
                if (visit(String.valueOf(byId.get(o.receiver()).room()))) {
                    deliver(o, 2);
                }
            }
        } else {
            for (DeliveryObject o : left) {
                report.add("object " + o.id() + " (" + o.category() + " for " + o.receiver()
                        + "): re-scheduled, not attempted after the failed confidential delivery");
            }
            left.clear();
        }
        timeline.add(now(), "leg", "Returning to the service start point " + startName);
        target = start;
        NavResult back = controller.goTo(start);
        target = null;
        timeline.add(now(), back.arrived() ? "back_at_start" : "nav_failed", back.arrived()
                ? "Robot back at " + startName + "; reporting: " + delivered() + " delivered"
                : "Could not return to " + startName + ": " + back.reason());
        return report;
    }

    private String deliver(DeliveryObject o, int attempt) {
        String kind = Terms.text(kb.once("delivery_execution_policy:object_kind(?, K)", Terms.integer(o.id())).get("K"));
        if (kb.holds("delivery_execution_policy:can_receive(?)", Terms.atom(o.receiver()))) {
            timeline.add(now(), "delivered", "Delivered object " + o.id() + " (" + o.category() + ", " + kind + ") to "
                    + o.receiver());
            report.add("object " + o.id() + " (" + o.category() + " for " + o.receiver() + ", " + kind
                    + "): delivered" + (attempt > 1 ? " on attempt " + attempt : ""));
            return "delivered";
        }
        String action = Terms.text(kb.once("delivery_execution_policy:failure_action(?, ?, A)", Terms.atom(kind),
                Terms.integer(attempt)).get("A"));
        timeline.add(now(), "not_delivered", "Could not deliver object " + o.id() + " (" + kind + ") to " + o.receiver()
                + ": not present; policy says " + action);
        if (!action.equals("retry_after_remaining")) {
            report.add("object " + o.id() + " (" + o.category() + " for " + o.receiver() + ", " + kind
                    + "): NOT delivered, receiver absent (" + action + ", attempt " + attempt + ")");
        }
        return action;
    }

    private boolean visit(String placeName) {
        Place p = place(placeName);
        timeline.add(now(), "leg", "Going to " + p.label());
        target = p;
        NavResult r = controller.goTo(p);
        target = null;
        if (r.arrived()) {
            timeline.add(now(), "task", String.format(Locale.ROOT, "Arrived at %s, localized %.2f m from it",
                    p.label(), r.localizationError()));
            return true;
        }
        timeline.add(now(), "nav_failed", "Could not reach " + p.label() + ": " + r.reason());
        report.add("the robot could not reach " + p.label() + ": " + r.reason());
        return false;
    }

    private Place place(String name) {
        Optional<Place> p = world.findPlace(name);
        if (p.isEmpty()) {
            throw new IllegalArgumentException("the world " + world.source() + " has no place '" + name
                    + "' that the plan needs");
        }
        return p.get();
    }

    private static List<DeliveryObject> objectsOf(List<DeliveryObject> objects, String person) {
        return objects.stream().filter(o -> o.receiver().equals(person)).toList();
    }

    private long delivered() {
        return report.stream().filter(l -> l.contains("): delivered")).count();
    }

    private long now() {
        return Math.round(controller.sim().time() * 1000);
    }
}
