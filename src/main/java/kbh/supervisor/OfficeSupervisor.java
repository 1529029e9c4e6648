package kbh.supervisor;

import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.Terms;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.service.MissionResult;
import kbh.sim.RobotState;
import kbh.world.Place;

/**
 * The office's Executive Supervisor (section 5.2): the secretary's object
 * requests enter through the HRI panel thread, the KB Planner plans them on
 * the planner thread, and the robot controller thread carries out a
 * delivery round when one is started; brake, faults and shut-down are the
 * {@link SupervisorCore}'s, as in the hospital. The office robot plans at
 * the desk: objects entered while it is out wait for its next round.
 *
 * <p>Any thread may call the public methods.
 */
public final class OfficeSupervisor implements EmergencyBrake {
    private final SupervisorCore core;
    private final OfficePlanner planner;
    private final String startPoint;
    private final OfficeRound round;
    /** Objects entered and not yet sent out; the robot controller thread puts re-scheduled ones back. */
    private final List<DeliveryObject> waiting = new CopyOnWriteArrayList<>();
    private volatile DeliveryPlan plan;
    private volatile List<DeliveryObject> planned = List.of();

    /**
     * @param planner the KB Planner of the office Policy-Base; its EDB objects become the secretary's
     * @param controller the robot's Controller on its simulated world
     * @param timeline where events are recorded
     */
    public OfficeSupervisor(OfficePlanner planner, Controller controller, Timeline timeline) {
        this.planner = planner;
        KBPlanner kb = planner.kb();
        var s = kb.once("delivery_execution_policy:service_start_point(S)");
        this.startPoint = s == null ? "the start point" : Terms.text(s.get("S"));
        if (controller.sim().model().findPlace(startPoint).isEmpty()) {
            // Refused now, not when the first round would set off: the robot must be able to come back.
            throw new IllegalArgumentException("the Policy-Base's service_start_point (" + startPoint
                    + ") is not a place of the world " + controller.sim().model().source().getFileName());
        }
        this.core = new SupervisorCore(controller, timeline);
        this.round = new OfficeRound(core, kb, startPoint, objects -> waiting.addAll(0, objects));
        planner.setObjects(List.of()); // the secretary's objects, not the sample facts, are the dynamic EDB
    }

    /** IDLE to IN_SERVICE: starts the four threads; the robot waits at the desk for a round. */
    public void activate() {
        core.startService();
        core.activate(round, "Executive Supervisor in service at " + startPoint + "; simulator initialized");
    }

    /** @return the current state */
    public SupervisorState state() {
        return core.state();
    }

    /** @return the event timeline */
    public Timeline timeline() {
        return core.timeline();
    }

    /** @return the Controller, for read-only use such as planning a path to show progress */
    public Controller controller() {
        return core.controller();
    }

    /** @return a snapshot of the robot's pose */
    public RobotState robot() {
        return core.controller().sim().robotState();
    }

    /** @return the Policy-Base's service start point, e.g. secretaryDesk */
    public String startPoint() {
        return startPoint;
    }

    /** @return the person database of the Policy-Base */
    public List<Person> persons() {
        return planner.persons();
    }

    /**
     * Request Service: an object to deliver enters through the HRI panel thread and waits for a round.
     *
     * @return completes with the number of objects waiting, or -1 when the supervisor shut down first
     */
    public CompletableFuture<Integer> request(DeliveryObject o) {
        return core.onHriThread(() -> {
            waiting.add(o);
            return CompletableFuture.completedFuture(waiting.size());
        }, -1);
    }

    /** Takes a waiting object out; completes with it, or with null when no such object waits. */
    public CompletableFuture<DeliveryObject> cancel(long id) {
        return core.onHriThread(() -> {
            for (DeliveryObject o : waiting) {
                if (o.id() == id) {
                    waiting.remove(o);
                    plan = null;
                    return CompletableFuture.completedFuture(o);
                }
            }
            return CompletableFuture.completedFuture(null);
        }, null);
    }

    /**
     * Schedule Service: plans the waiting objects on the planner thread and records the plan, or the
     * Policy-Base's refusal, on the timeline.
     *
     * @throws IllegalStateException (in the future) while the robot is out: the office robot plans at the desk
     */
    public CompletableFuture<DeliveryPlan> schedule() {
        return core.onPlannerThread(() -> {
            if (round.underWay()) {
                throw new IllegalStateException("the robot is out on a round; the office robot plans at the desk");
            }
            List<DeliveryObject> objects = List.copyOf(waiting);
            planner.setObjects(objects);
            DeliveryPlan p = planner.plan();
            planned = objects;
            plan = p;
            timeline().add(core.simMillis(), p.valid() ? "plan" : "refused", p.valid()
                    ? "Plan: persons " + p.persons() + ", locations " + p.locations()
                    : "Request refused before the robot moves: " + p.reason());
            return p;
        });
    }

    /** @return the last schedule while it still stands (not after a start or a cancel), or null */
    public DeliveryPlan currentPlan() {
        return plan;
    }

    /** @return true when the last schedule is of exactly the objects waiting now */
    public boolean planned() {
        return plan != null && planned.equals(waiting);
    }

    /**
     * @return the Policy-Base's explanation, one line per step, of the round under way or else of the
     *     waiting objects (runs on the planner thread)
     */
    public CompletableFuture<List<String>> explain() {
        return core.onPlannerThread(() -> {
            if (!round.underWay()) {
                // While the robot is out, the EDB holds its round: the explanation is of the round under way.
                planner.setObjects(List.copyOf(waiting));
            }
            var r = planner.kb().once("explain_plan:explain_plan(L)");
            return r == null ? List.<String>of() : Terms.strings(r.get("L"));
        });
    }

    /**
     * Start Service: sends the waiting objects out on a round, which the robot controller thread carries
     * out; they must have been scheduled, with a valid plan.
     *
     * @param whenDone told on the robot controller thread what the round achieved; after a fault the
     *     report says "failed: why" and the supervisor is BRAKED
     * @return the objects sent out, or an empty list when nothing was started
     */
    public List<DeliveryObject> startRound(Consumer<MissionResult> whenDone) {
        synchronized (round) {
            DeliveryPlan p = plan;
            if (round.underWay() || waiting.isEmpty() || p == null || !p.valid() || !planned()) {
                return List.of();
            }
            List<DeliveryObject> objects = List.copyOf(waiting);
            waiting.removeAll(objects);
            plan = null;
            round.start(objects, whenDone);
            return objects;
        }
    }

    /** @return true while a round is under way (started and its result not yet handed over) */
    public boolean roundUnderWay() {
        return round.underWay();
    }

    /** @return the objects of the round under way, or none */
    public List<DeliveryObject> roundObjects() {
        return round.objects();
    }

    /** @return the objects waiting for a round */
    public List<DeliveryObject> waiting() {
        return List.copyOf(waiting);
    }

    /** @return what the robot is doing now, said to people */
    public String activity() {
        return round.activity();
    }

    /** @return the place the robot is driving to now, or null */
    public Place currentTarget() {
        return round.target();
    }

    /** Stop Service / brake: halts the robot at once; completes true when it moved to BRAKED. */
    @Override
    public CompletableFuture<Boolean> brake(String reason) {
        return core.brake(reason);
    }

    /** Releases the brake; completes true when it moved back to IN_SERVICE. */
    @Override
    public CompletableFuture<Boolean> release(String reason) {
        return core.release(reason);
    }

    /** Calls the listener on the robot controller thread each time the robot waits at the desk with nothing to do. */
    public void onIdleAtStart(Runnable listener) {
        core.onIdleAtStart(listener);
    }

    /** Stops the simulation at the current step (meant for the robot controller thread); call shutdown afterwards. */
    public void haltSimulation() {
        core.haltSimulation();
    }

    /** Shuts down through BRAKED to IDLE and stops the threads; waiting objects stay on record. */
    public void shutdown() {
        core.shutdown();
    }
}
