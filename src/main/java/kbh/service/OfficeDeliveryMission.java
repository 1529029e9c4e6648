package kbh.service;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.function.Function;
import java.util.function.LongSupplier;
import kbh.controller.NavOutcome;
import kbh.controller.NavResult;
import kbh.planner.KBPlanner;
import kbh.planner.Terms;
import kbh.planner.office.DeliveryObject;
import kbh.supervisor.Timeline;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.jpl7.Term;

/**
 * The office object-delivery service loop (section 5.2.1, service executing
 * phase). The Policy-Base's delivery_execution_policy says everything that is
 * decided: the visits (rooms, and whom to serve at each, in the plan's
 * order), whether a person can receive, and what to do when a delivery fails
 * (abort and return for a confidential one, retry an urgent one once after
 * the rest, give up on a regular one). This class only drives and reports;
 * at the end the robot returns to its start point. It runs on the Executive
 * Supervisor's robot controller thread and drives through its Behavior
 * Coordinator.
 */
public final class OfficeDeliveryMission {
    private final KBPlanner kb;
    private final Function<Place, NavResult> drive;
    private final WorldModel world;
    private final Timeline timeline;
    private final LongSupplier simMillis;
    private final List<String> report = new ArrayList<>();
    private volatile Place target;
    private volatile String activity = "setting off";

    /**
     * Prepares a mission in the given world; policies are asked of kb.
     *
     * @param drive drives the robot to a place and says how it went (the Controller's goTo, through the
     *     Behavior Coordinator)
     * @param simMillis the simulated clock, in milliseconds
     */
    public OfficeDeliveryMission(KBPlanner kb, Function<Place, NavResult> drive, WorldModel world, Timeline timeline,
            LongSupplier simMillis) {
        this.kb = kb;
        this.drive = drive;
        this.world = world;
        this.timeline = timeline;
        this.simMillis = simMillis;
    }

    /** @return the place the robot is driving to now, or null */
    public Place target() {
        return target;
    }

    /** @return what the round is doing now, e.g. "going to Room 8408" or "returning to secretaryDesk" */
    public String activity() {
        return activity;
    }

    /** One visit of the Policy-Base's delivery_visits/1. */
    private record Visit(long room, List<String> persons) {
    }

    /**
     * Carries out the plan for the objects now in the EDB (the KB Planner's plan must be valid).
     *
     * @param objects the objects of the request, as in the EDB
     * @return what was delivered, what not and why, and what waits for the next round
     * @throws IllegalArgumentException before the robot moves, when a room of the plan is not in the world
     */
    public MissionResult run(List<DeliveryObject> objects) {
        Map<Long, DeliveryObject> byId = new LinkedHashMap<>();
        objects.forEach(o -> byId.put(o.id(), o));
        Place start = place(Terms.text(kb.once("delivery_execution_policy:service_start_point(S)").get("S")));
        List<Visit> visits = visits();
        for (Visit v : visits) {
            place(String.valueOf(v.room()));
        }
        List<DeliveryObject> left = new ArrayList<>(objects);
        List<DeliveryObject> retry = new ArrayList<>();
        List<DeliveryObject> rescheduled = new ArrayList<>();
        String abortedWhy = null;
        for (Visit v : visits) {
            NavResult r = drive(place(String.valueOf(v.room())), "Going to");
            if (r.outcome() == NavOutcome.ABORTED) {
                abortedWhy = "the round was called off";
                break;
            }
            String unreachable = r.arrived() ? null : "the robot could not reach Room " + v.room() + ": " + r.reason();
            for (String person : v.persons()) {
                for (long id : objectsFor(person)) {
                    DeliveryObject o = byId.get(id);
                    left.remove(o);
                    String action = unreachable == null ? deliver(o, 1) : failed(o, 1, unreachable);
                    if (action.equals("abort_and_return")) {
                        // Thesis 5.2.1: return to the start point, report the failure and re-schedule the service.
                        rescheduled.add(o);
                        abortedWhy = "the confidential delivery of object " + o.id() + " failed";
                        break;
                    }
                    if (action.equals("retry_after_remaining")) {
                        retry.add(o);
                    }
                }
                if (abortedWhy != null) {
                    break;
                }
            }
            if (abortedWhy != null) {
                break;
            }
        }
        if (abortedWhy != null) {
            rescheduled.addAll(retry);
            rescheduled.addAll(left);
        } else {
            for (DeliveryObject o : retry) {
                NavResult r = drive(place(String.valueOf(roomOf(o.receiver()))), "Going back to");
                if (r.outcome() == NavOutcome.ABORTED) {
                    abortedWhy = "the round was called off";
                    rescheduled.add(o);
                } else if (r.arrived()) {
                    deliver(o, 2);
                } else {
                    failed(o, 2, "the robot could not reach Room " + roomOf(o.receiver()) + ": " + r.reason());
                }
            }
        }
        for (DeliveryObject o : rescheduled) {
            report.add("object " + o.id() + " (" + o.category() + " for " + o.receiver() + ", " + kindOf(o)
                    + "): re-scheduled for the next round (" + abortedWhy + ")");
        }
        if (abortedWhy != null && abortedWhy.equals("the round was called off")) {
            // A shut-down or cancel called the robot off: it does not drive home on its own.
            return new MissionResult(List.copyOf(report), List.copyOf(rescheduled));
        }
        timeline.add(now(), "leg", "Returning to the service start point " + start.name());
        activity = "returning to " + start.name();
        target = start;
        NavResult back = drive.apply(start);
        target = null;
        timeline.add(now(), back.arrived() ? "back_at_start" : "nav_failed", back.arrived()
                ? "Robot back at " + start.name() + "; reporting: " + delivered() + " delivered"
                        + (rescheduled.isEmpty() ? "" : ", " + rescheduled.size() + " re-scheduled")
                : "Could not return to " + start.name() + ": " + back.reason());
        return new MissionResult(List.copyOf(report), List.copyOf(rescheduled));
    }

    private List<Visit> visits() {
        List<Visit> out = new ArrayList<>();
        for (Term v : Terms.list(kb.once("delivery_execution_policy:delivery_visits(V)").get("V"))) {
            out.add(new Visit(v.arg(1).longValue(), Terms.strings(v.arg(2))));
        }
        return out;
    }

    private List<Long> objectsFor(String person) {
        List<Long> ids = new ArrayList<>();
        for (Term t : Terms.list(kb.once("delivery_execution_policy:objects_for(?, Ids)", Terms.atom(person)).get("Ids"))) {
            ids.add(t.longValue());
        }
        return ids;
    }

    private long roomOf(String person) {
        return kb.once("person_facts:person(?, _, _, _, Room, _)", Terms.atom(person)).get("Room").longValue();
    }

    private String deliver(DeliveryObject o, int attempt) {
        if (kb.holds("delivery_execution_policy:can_receive(?)", Terms.atom(o.receiver()))) {
            String kind = kindOf(o);
            activity = "handing object " + o.id() + " to " + o.receiver();
            timeline.add(now(), "delivered", "Delivered object " + o.id() + " (" + o.category() + ", " + kind + ") to "
                    + o.receiver());
            report.add("object " + o.id() + " (" + o.category() + " for " + o.receiver() + ", " + kind
                    + "): delivered" + (attempt > 1 ? " on attempt " + attempt : ""));
            return "delivered";
        }
        return failed(o, attempt, o.receiver() + " is not present");
    }

    /**
     * A delivery that could not be made: the Policy-Base's failure_action/3 says what follows.
     *
     * @return the action (abort_and_return, retry_after_remaining, give_up)
     */
    private String failed(DeliveryObject o, int attempt, String why) {
        String kind = kindOf(o);
        String action = Terms.text(kb.once("delivery_execution_policy:failure_action(?, ?, A)", Terms.atom(kind),
                Terms.integer(attempt)).get("A"));
        timeline.add(now(), "not_delivered", "Could not deliver object " + o.id() + " (" + kind + ") to " + o.receiver()
                + ": " + why + "; policy says " + action);
        if (action.equals("give_up")) {
            report.add("object " + o.id() + " (" + o.category() + " for " + o.receiver() + ", " + kind
                    + "): NOT delivered, " + why + " (give_up, attempt " + attempt + ")");
        }
        return action;
    }

    private String kindOf(DeliveryObject o) {
        return Terms.text(kb.once("delivery_execution_policy:object_kind(?, K)", Terms.integer(o.id())).get("K"));
    }

    private NavResult drive(Place p, String verb) {
        timeline.add(now(), "leg", verb + " " + p.label());
        activity = verb.toLowerCase(Locale.ROOT) + " " + p.label();
        target = p;
        NavResult r = drive.apply(p);
        target = null;
        if (r.arrived()) {
            timeline.add(now(), "task", String.format(Locale.ROOT, "Arrived at %s, localized %.2f m from it",
                    p.label(), r.localizationError()));
        } else if (r.outcome() != NavOutcome.ABORTED) {
            timeline.add(now(), "nav_failed", "Could not reach " + p.label() + ": " + r.reason());
        }
        return r;
    }

    private Place place(String name) {
        Optional<Place> p = world.findPlace(name);
        if (p.isEmpty()) {
            throw new IllegalArgumentException("the plan needs room '" + name + "', which the world "
                    + world.source().getFileName() + " does not have; the robot did not move");
        }
        return p.get();
    }

    private long delivered() {
        return report.stream().filter(l -> l.contains("): delivered")).count();
    }

    private long now() {
        return simMillis.getAsLong();
    }
}
