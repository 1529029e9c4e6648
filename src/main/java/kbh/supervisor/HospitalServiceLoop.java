package kbh.supervisor;

import java.util.Locale;
import java.util.Optional;
import kbh.controller.Controller;
import kbh.controller.NavOutcome;
import kbh.controller.NavResult;
import kbh.service.ChangeLocation;
import kbh.service.ServiceCoordinator;
import kbh.service.ServicePlanSource;
import kbh.service.TaskExecutor;
import kbh.service.TaskOutcome;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * What the hospital's robot controller thread runs: the Service
 * Coordinator's loop task by task, each change-location task through the
 * Behavior Coordinator and the Controller, and the return to the start
 * point when the plan is empty.
 */
final class HospitalServiceLoop implements ServiceLoop, TaskExecutor {
    private final SupervisorCore core;
    private final Controller controller;
    private final WorldModel world;
    private final Place start;
    private final ServiceCoordinator coordinator;
    private volatile String activity = "waiting for the Start Service command";
    /** Where the robot is driving now, or null; read by the HRI console's progress line. */
    private volatile Place target;
    private boolean atStart = true;
    private int leg;

    HospitalServiceLoop(SupervisorCore core, Place start, ServicePlanSource plans) {
        this.core = core;
        this.controller = core.controller();
        this.world = controller.sim().model();
        this.start = start;
        this.coordinator = new ServiceCoordinator(plans, this, core.timeline(), core::simMillis);
    }

    ServiceCoordinator coordinator() {
        return coordinator;
    }

    @Override
    public boolean runNext() {
        if (coordinator.runNextTask()) {
            atStart = false;
            return true;
        }
        if (!atStart) {
            returnToStart();
            return true;
        }
        activity = "at the start point, " + start.label() + ", waiting for requests";
        return false;
    }

    @Override
    public String activity() {
        return activity;
    }

    @Override
    public Place target() {
        return target;
    }

    private void returnToStart() {
        activity = "returning to the start point, " + start.label();
        target = start;
        NavResult r = core.drive("return to the start point", () -> controller.goTo(start));
        target = null;
        if (r.arrived()) {
            atStart = true;
            core.timeline().add(core.simMillis(), "back_at_start", "Robot back at its start point, " + start.label()
                    + String.format(Locale.ROOT, " (localized %.2f m from it)", r.localizationError()));
        } else if (!core.halting()) {
            core.timeline().add(core.simMillis(), "nav_failed", "Could not return to " + start.name() + ": "
                    + r.reason());
            core.fault("the robot cannot reach its start point: " + r.reason());
        }
    }

    @Override
    public TaskOutcome changeLocation(ChangeLocation task) {
        Optional<Place> place = world.findPlace(task.place());
        if (place.isEmpty()) {
            return TaskOutcome.failed("the world has no place named " + task.place());
        }
        leg++;
        activity = "going to " + place.get().label() + " to " + task.purpose();
        core.timeline().add(core.simMillis(), "leg", "Target location #" + leg + " is " + place.get().label()
                + " (" + place.get().id() + "): " + task.purpose());
        target = place.get();
        NavResult r = core.drive("change location to " + place.get().label(), () -> controller.goTo(place.get()));
        target = null;
        if (r.outcome() == NavOutcome.ABORTED) {
            return new TaskOutcome(false, true, "called off on the way to " + task.place());
        }
        if (r.arrived()) {
            return new TaskOutcome(true, false, String.format(Locale.ROOT, "arrived and localized %.2f m from %s",
                    r.localizationError(), task.place()));
        }
        return TaskOutcome.failed(r.outcome().name().toLowerCase(Locale.ROOT) + " on the way to " + task.place()
                + ": " + r.reason());
    }
}
