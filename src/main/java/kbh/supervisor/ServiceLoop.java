package kbh.supervisor;

import java.util.Locale;
import java.util.Optional;
import kbh.controller.Controller;
import kbh.controller.NavOutcome;
import kbh.controller.NavResult;
import kbh.memory.Experience;
import kbh.service.ServiceCoordinator;
import kbh.service.TaskExecutor;
import kbh.service.TaskOutcome;
import kbh.service.Visit;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * What the robot controller thread runs in every setting: the Service
 * Coordinator's loop visit by visit, each change of location through the
 * Behavior Coordinator and the Controller, and the return to the start point
 * when the plan is done. Called only on the robot controller thread, but for
 * {@link #abortIfNobodyLeft}, which a cancel calls from the planner thread.
 */
final class ServiceLoop implements TaskExecutor {
    private final SupervisorCore core;
    private final Setting setting;
    private final Planning planning;
    private final Controller controller;
    private final WorldModel world;
    private final ServiceCoordinator coordinator;
    private volatile String activity = "waiting for the Start Service command";
    /** Where the robot is driving now, or null; read by the HRI console's progress line. */
    private volatile Place target;
    private boolean atStart = true;
    private int leg;
    /** The named place the robot last reached, or null when it stopped between places; controller thread. */
    private volatile String lastPlace;
    private volatile LegUnderWay underWay;
    /** The visit being made now (driving there, or its tasks on arrival), or null; read by status and ETAs. */
    private volatile Visit visitUnderWay;
    /** The requests the leg under way serves, or none; guarded by this, so a cancel aborts only its own leg. */
    private java.util.Set<Long> drivingFor = java.util.Set.of();

    ServiceLoop(SupervisorCore core, Setting setting, Planning planning) {
        this.core = core;
        this.setting = setting;
        this.planning = planning;
        this.controller = core.controller();
        this.world = controller.sim().model();
        this.coordinator = new ServiceCoordinator(planning, this, core.timeline(), core::simMillis,
                planning.memory.recorder());
        this.lastPlace = setting.startPoint().name();
    }

    /**
     * Where the robot is for an estimate of arrival times: the named place it last reached (or set off from), and
     * when the leg under way began.
     */
    kbh.memory.EtaEstimator.Position position() {
        LegUnderWay l = underWay;
        long now = core.simMillis();
        return l == null ? new kbh.memory.EtaEstimator.Position(lastPlace, now, -1)
                : new kbh.memory.EtaEstimator.Position(l.from(), now, l.startMs());
    }

    /** The leg being driven: from where (a place name, or null), to where, since when. */
    private record LegUnderWay(String from, String to, long startMs) {
    }

    ServiceCoordinator coordinator() {
        return coordinator;
    }

    /**
     * Carries out the next piece of work, stepping the world through the Controller.
     *
     * @return false when there is nothing to do and the robot waits at its start
     */
    boolean runNext() {
        boolean ran;
        try {
            ran = coordinator.runNextTask();
        } finally {
            visitUnderWay = null;
        }
        if (ran) {
            atStart = false;
            return true;
        }
        if (!atStart) {
            returnToStart();
            return true;
        }
        if (planning.roundAway()) {
            planning.endRoundIfNothingLeft(); // every request of the round was withdrawn before the robot set off
        }
        activity = "at the start point, " + setting.startPoint().label() + ", waiting for requests";
        return false;
    }

    /** @return what the robot is doing now, said to people */
    String activity() {
        return activity;
    }

    /** @return the visit the robot is making now, or null */
    Visit visitUnderWay() {
        return visitUnderWay;
    }

    /** @return the place the robot is driving to now, or null when it is not driving */
    Place target() {
        return target;
    }

    /**
     * Stops the leg under way when none of the requests it serves is outstanding any more (cancels took them
     * out, one by one or at once).
     *
     * @return true when a leg was stopped
     */
    synchronized boolean abortIfNobodyLeft() {
        if (!drivingFor.isEmpty() && drivingFor.stream().noneMatch(planning::isOutstanding)) {
            controller.abort();
            return true;
        }
        return false;
    }

    /**
     * The leg about to begin serves these requests: a cancel from now on stops it (abortIfNobodyLeft).
     *
     * @return false when none of them is outstanding any more: the leg is not driven
     */
    private synchronized boolean setOff(java.util.Set<Long> serving) {
        if (serving.stream().noneMatch(planning::isOutstanding)) {
            return false;
        }
        drivingFor = serving;
        return true;
    }

    private NavResult drive(String behaviour, Place place) {
        underWay = new LegUnderWay(lastPlace, place.name(), core.simMillis());
        NavResult r = core.drive(behaviour, () -> controller.goTo(place));
        underWay = null;
        lastPlace = r.arrived() ? place.name() : null;
        synchronized (this) {
            drivingFor = java.util.Set.of();
            if (!core.halting()) {
                controller.clearAbort(); // a cancel that came as the leg ended is not for the next leg
            }
        }
        return r;
    }

    private void returnToStart() {
        if (core.halting()) {
            return;
        }
        Place start = setting.startPoint();
        activity = "returning to the start point, " + start.label();
        String setOff = setting.returningText(start);
        if (setOff != null) {
            core.timeline().add(core.simMillis(), "leg", setOff);
        }
        target = start;
        NavResult r = drive("return to the start point", start);
        target = null;
        if (r.arrived()) {
            atStart = true;
            int[] counts = planning.roundEnded().join();
            core.timeline().add(core.simMillis(), "back_at_start", setting.backAtStartText(start,
                    r.localizationError(), counts[0], counts[1]));
        } else if (!core.halting()) {
            core.timeline().add(core.simMillis(), "nav_failed", "Could not return to " + start.name() + ": "
                    + r.reason());
            core.fault("the robot cannot reach its start point: " + r.reason());
        }
    }

    /** @return the length of the path the Controller plans from here to the place, or NaN when it finds none */
    private double plannedMetres(Place place) {
        var path = controller.plan(place.x(), place.y());
        if (path.isEmpty()) {
            return Double.NaN;
        }
        kbh.sim.RobotState at = controller.sim().robotState();
        double metres = 0;
        double x = at.x();
        double y = at.y();
        for (kbh.world.Point2 p : path.get()) {
            metres += Math.hypot(p.x() - x, p.y() - y);
            x = p.x();
            y = p.y();
        }
        return metres;
    }

    @Override
    public TaskOutcome changeLocation(Visit visit, String purposes) {
        long requestId = visit.tasks().get(0).requestId();
        Optional<Place> found = world.findPlace(visit.place());
        if (found.isEmpty()) {
            return TaskOutcome.failed("the world has no place named " + visit.place());
        }
        Place place = found.get();
        java.util.Set<Long> serving = new java.util.HashSet<>();
        visit.tasks().forEach(t -> serving.add(t.requestId()));
        if (core.halting() || !setOff(serving)) {
            // Everyone the leg was for was cancelled as it was about to begin: wait for the plan without them.
            planning.settle();
            return new TaskOutcome(false, true, "called off before the leg to " + visit.place());
        }
        leg++;
        visitUnderWay = visit;
        activity = "going to " + place.label() + " to " + purposes;
        core.timeline().add(core.simMillis(), "leg", setting.legText(leg, place, visit.again(), purposes), requestId);
        target = place;
        String from = lastPlace;
        double planned = plannedMetres(place);
        NavResult r = drive("change location to " + place.label(), place);
        target = null;
        Experience.Leg driven = new Experience.Leg(from, place.name(), planned, r.pathLength(),
                Math.round(r.startTime() * 1000), Math.round(r.endTime() * 1000),
                r.outcome().name().toLowerCase(Locale.ROOT));
        if (r.outcome() == NavOutcome.ABORTED) {
            activity = "stopped on the way to " + place.label() + ": the leg was called off";
            return new TaskOutcome(false, true, "called off on the way to " + visit.place(), driven);
        }
        if (r.arrived()) {
            String text = setting.arrivedText(place, r.localizationError());
            if (text != null) {
                core.timeline().add(core.simMillis(), "arrived", text, requestId);
            }
            return new TaskOutcome(true, false, String.format(Locale.ROOT, "arrived and localized %.2f m from %s",
                    r.localizationError(), visit.place()), driven);
        }
        core.timeline().add(core.simMillis(), "nav_failed", "Could not reach " + place.label() + ": " + r.reason(),
                requestId);
        return TaskOutcome.failed(r.outcome().name().toLowerCase(Locale.ROOT) + " on the way to " + visit.place()
                + ": " + r.reason(), driven);
    }
}
