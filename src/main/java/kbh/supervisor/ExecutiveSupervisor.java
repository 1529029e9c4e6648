package kbh.supervisor;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import kbh.controller.Controller;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;
import kbh.service.Service;
import kbh.service.ServiceCoordinator;
import kbh.service.ServicePlanSource;
import kbh.service.Services;
import kbh.sim.RobotState;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The hospital's Executive Supervisor, the kernel of the robot (section 4.1,
 * Fig. 5.3.3-2): it accepts people's requests, consults the KB Planner, hands
 * the plan to the Service Coordinator and commands the Controller, with the
 * thesis's four threads (HRI panel, planner, robot controller, emergency
 * brake) and its three states (IDLE, IN_SERVICE, BRAKED). The threads and
 * states are the {@link SupervisorCore}'s, shared with the office's
 * {@link OfficeSupervisor}.
 *
 * <p>Any thread may call the public methods; each one posts its work to the
 * thread that owns it and returns a future.
 */
public final class ExecutiveSupervisor implements EmergencyBrake {
    private static final Logger LOG = LoggerFactory.getLogger(ExecutiveSupervisor.class);

    private final SupervisorCore core;
    private final RequestManager requests = new RequestManager();
    private final Controller controller;
    private final WorldModel world;
    private final Map<String, HospitalUser> users = new HashMap<>();
    private final HospitalPlanning planning;
    private final HospitalServiceLoop loop;
    private final ServiceCoordinator coordinator;

    /**
     * @param planner the KB Planner of the hospital Policy-Base
     * @param controller the robot's Controller on its simulated world
     * @param startPlace where the robot starts and returns (the Policy-Base's robot_start_location)
     * @param timeline where events are recorded
     */
    public ExecutiveSupervisor(HospitalPlanner planner, Controller controller, Place startPlace, Timeline timeline) {
        this.controller = controller;
        this.world = controller.sim().model();
        for (HospitalUser u : planner.users()) {
            users.put(u.id(), u);
        }
        core = new SupervisorCore(controller, timeline);
        planning = new HospitalPlanning(core, planner, requests);
        loop = new HospitalServiceLoop(core, startPlace, new PlanSource());
        coordinator = loop.coordinator();
    }

    /** IDLE to IN_SERVICE: starts the four threads. */
    public void activate() {
        core.activate(loop, "Executive Supervisor in service; simulator initialized");
    }

    /** @return the current state */
    public SupervisorState state() {
        return core.state();
    }

    /** @return the event timeline */
    public Timeline timeline() {
        return core.timeline();
    }

    /** @return the service request manager */
    public RequestManager requests() {
        return requests;
    }

    /** Request Service: a person's request goes to the HRI panel thread, then to the planner at once. */
    public CompletableFuture<Ack> submit(RequestForm form) {
        return core.onHriThread(() -> intake(form),
                Ack.refused(0, "the Executive Supervisor shut down before the request was taken", null));
    }

    /** Schedule Service: records the plan in force as the schedule and returns it. */
    public CompletableFuture<ServicePlan> schedule() {
        return planning.replan("schedule").thenApply(plan -> {
            timeline().add(simMillis(), "plan", "Service plan generated: " + describe(plan));
            return plan;
        });
    }

    /** Reschedule Service: plans the outstanding requests again, merged with what is left of the last plan. */
    public CompletableFuture<ServicePlan> reschedule() {
        return planning.replan("reschedule").thenApply(plan -> {
            timeline().add(simMillis(), "plan", "Service rescheduled: " + describe(plan));
            return plan;
        });
    }

    /** Start Service: the robot begins the service loop. */
    public void startService() {
        if (!core.serviceStarted()) {
            core.startService();
            timeline().add(simMillis(), "start", "Start Service: the robot begins the service loop");
        }
    }

    /** @return true once Start Service was given */
    public boolean serviceStarted() {
        return core.serviceStarted();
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

    /**
     * Cancels a request wherever it stands: queued, or being served (the robot stops that leg).
     *
     * @return false when it was not outstanding
     */
    public boolean cancel(long requestId, String by) {
        Service current = coordinator.current();
        if (!requests.cancel(requestId, by)) {
            return false;
        }
        coordinator.forget(requestId);
        if (current != null && current.requestId() == requestId) {
            controller.abort();
        }
        timeline().add(simMillis(), "cancelled", "Request " + requestId + " cancelled by " + by);
        planning.replan("cancel").join();
        return true;
    }

    /** Calls the given listener on the controller thread each time the robot waits at its start with nothing to do. */
    public void onIdleAtStart(Runnable listener) {
        core.onIdleAtStart(listener);
    }

    /**
     * Stops the simulation at the current step. Meant for the robot controller thread (a step
     * observer, the idle listener), so that a headless run ends at an exact simulated time;
     * call {@link #shutdown()} afterwards.
     */
    public void haltSimulation() {
        core.haltSimulation();
    }

    /** @return the plan in force, without the requests that ended meanwhile */
    public ServicePlan currentPlan() {
        return planning.currentPlan();
    }

    /** @return a snapshot of the robot's pose */
    public RobotState robot() {
        return controller.sim().robotState();
    }

    /** @return what the robot is doing now, said to people */
    public String activity() {
        return loop.activity();
    }

    /** @return the behaviour that holds the drive base now, or null when the robot stands */
    public String baseHolder() {
        return core.baseHolder();
    }

    /** @return the place the robot is driving to now, or null when it is not driving */
    public Place currentTarget() {
        return loop.target();
    }

    /** @return whether the Policy-Base lets this user withdraw this outstanding request */
    public CompletableFuture<Boolean> mayCancel(String userId, long requestId) {
        return planning.mayCancel(userId, requestId);
    }

    /** @return the Policy-Base's explanation of the plan in force, one line per step (runs on the planner thread) */
    public CompletableFuture<List<String>> explain() {
        return planning.explain();
    }

    /** @return the Controller, for read-only use such as planning a path to show progress */
    public Controller controller() {
        return controller;
    }

    /** @return the service being carried out, or null */
    public Service currentService() {
        return coordinator.current();
    }

    /** @return the user database of the Policy-Base, by id */
    public Map<String, HospitalUser> users() {
        return Map.copyOf(users);
    }

    /** Shuts down through BRAKED to IDLE and stops the threads; outstanding requests stay on record. */
    public void shutdown() {
        core.shutdown();
    }

    long simMillis() {
        return core.simMillis();
    }

    /** @return "nurse A. Mim" for a user id, or the id when the user is unknown */
    public String describeUser(String id) {
        HospitalUser u = users.get(id);
        return u == null ? id : u.category() + " " + u.name();
    }

    private CompletableFuture<Ack> intake(RequestForm form) {
        String missing = form.missingField();
        if (missing != null) {
            return CompletableFuture.completedFuture(Ack.refused(0, "the request has no '" + missing + "'",
                    currentPlan()));
        }
        if (!Services.NAMES.contains(form.service())) {
            return CompletableFuture.completedFuture(Ack.refused(0, "unknown service '" + form.service()
                    + "'; the robot provides " + String.join(", ", Services.NAMES), currentPlan()));
        }
        for (String place : List.of(form.from(), form.to())) {
            if (world.findPlace(place).isEmpty()) {
                return CompletableFuture.completedFuture(Ack.refused(0, "unknown place '" + place
                        + "'; the world has " + String.join(", ", world.placeNames()), currentPlan()));
            }
        }
        long id = requests.nextId();
        ServiceRequest r = new ServiceRequest(id, form.service(), form.requestedBy(), form.requestedFor(),
                world.findPlace(form.from()).get().name(), world.findPlace(form.to()).get().name());
        String text = "Service request " + id + " of " + describeUser(r.requestedBy()) + " received: "
                + r.service() + " for " + r.requestedFor() + " from " + r.from() + " to " + r.to();
        boolean inService = core.serviceStarted();
        return planning.submit(r, text).thenApply(ack -> {
            if (ack.accepted() && inService) {
                timeline().add(simMillis(), "plan", "Service rescheduled: " + describe(ack.plan()));
            }
            return ack;
        });
    }

    /** @return a plan as "request 3 (doctor A. Matin: guidePatient doctorsRoom -> vipCabin), ..." */
    public String describe(ServicePlan plan) {
        List<String> parts = new ArrayList<>();
        for (long id : plan.requests()) {
            ServiceRequest r = requests.get(id);
            if (r != null && requests.isOutstanding(id)) {
                parts.add("request " + id + " (" + describeUser(r.requestedBy()) + ": " + r.service() + " "
                        + r.from() + " -> " + r.to() + ")");
            }
        }
        return parts.isEmpty() ? "nothing to do" : String.join(", ", parts);
    }

    /** The supervisor's side of the service loop, for the Service Coordinator. */
    private final class PlanSource implements ServicePlanSource {
        @Override
        public List<Long> plannedOrder() {
            List<Long> out = new ArrayList<>();
            for (long id : planning.currentPlan().requests()) {
                if (requests.isOutstanding(id)) {
                    out.add(id);
                }
            }
            return out;
        }

        @Override
        public ServiceRequest request(long id) {
            return requests.get(id);
        }

        @Override
        public void completed(long id) {
            requests.complete(id);
            planning.replan("request " + id + " completed").join();
        }

        @Override
        public void failed(long id, String reason) {
            requests.fail(id, reason);
            LOG.warn("request {} failed: {}", id, reason);
            planning.replan("request " + id + " failed").join();
        }

        @Override
        public String describeUser(String userId) {
            return ExecutiveSupervisor.this.describeUser(userId);
        }
    }
}
