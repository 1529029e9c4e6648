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
    /** Whether the robot waits at a hand-over for a confirmation (set before activation); else it drives on. */
    private volatile boolean confirmHandOvers;
    private final HandOvers handOvers = new HandOvers();
    /** Who interrupted the last leg before it ended (a cancel, a request that preempts it), or null. */
    private String stoppedBy;

    ServiceLoop(SupervisorCore core, Setting setting, Planning planning) {
        this.core = core;
        this.setting = setting;
        this.planning = planning;
        this.controller = core.controller();
        this.world = controller.sim().model();
        this.coordinator = new ServiceCoordinator(planning, this, core.timeline(), core::simMillis,
                planning.memory().recorder());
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
        Planning.BreakOff breakOff = planning.nextBreakOff();
        if (breakOff != null) {
            atStart = false;
            runBreakOff(breakOff);
            return true;
        }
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
            // Every request of the round was withdrawn before the robot set off.
            answer("the end of a round with nothing left", planning.endRoundIfNothingLeft());
        }
        activity = "at the start point, " + setting.startPoint().label() + ", waiting for requests";
        return false;
    }

    /** From now on the robot waits at each hand-over for a confirmation, as long as the Policy-Base gives. */
    void confirmHandOvers(boolean confirm) {
        confirmHandOvers = confirm;
    }

    /** @return whether the robot waits at hand-overs for a confirmation */
    boolean confirmsHandOvers() {
        return confirmHandOvers;
    }

    /** Someone confirms that the hand-over of a request took place (any thread). */
    HandOverResult confirm(long requestId, String by) {
        boolean confirmed = handOvers.confirm(requestId, () -> core.timeline().add(core.simMillis(),
                kbh.util.EventKind.HANDOVER_CONFIRMED, "Hand-over of request " + requestId + " confirmed by " + by, requestId));
        return confirmed ? HandOverResult.CONFIRMED : HandOverResult.NOT_AWAITED;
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
            core.behaviors().interrupt("a cancel: nobody the leg serves is outstanding");
            return true;
        }
        return false;
    }

    /**
     * Stops the leg under way when it still serves these requests: a request the Policy-Base lets preempt it came
     * first (the leg that was asked about may have ended meanwhile, and the next begun). The leg learns by whom.
     *
     * @return true when a leg was stopped
     */
    synchronized boolean interruptDriving(java.util.Set<Long> serving, String by) {
        if (drivingFor.isEmpty() || !drivingFor.equals(serving)) {
            return false;
        }
        core.behaviors().interrupt(by);
        return true;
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
        DriveCommand leg = new DriveCommand(controller, behaviour, place);
        core.behaviors().run(leg);
        NavResult r = leg.result();
        stoppedBy = leg.stoppedBy();
        underWay = null;
        lastPlace = r.arrived() ? place.name() : null;
        synchronized (this) {
            drivingFor = java.util.Set.of();
            if (!core.halting()) {
                core.behaviors().forgetInterruption(); // a cancel that came as the leg ended is not for the next leg
            }
        }
        return r;
    }

    /**
     * @return the planner thread's answer to a question, picked up on a later tick of this thread (no join)
     * @throws java.util.concurrent.CompletionException when the planner thread failed to answer
     */
    @Override
    public <T> T answer(String what, java.util.concurrent.CompletableFuture<T> question) {
        AnswerCommand<T> a = new AnswerCommand<>(what, question);
        core.behaviors().run(a);
        return a.answer();
    }

    private void returnToStart() {
        if (core.halting()) {
            return;
        }
        Place start = setting.startPoint();
        activity = "returning to the start point, " + start.label();
        String setOff = setting.words().returning(start);
        if (setOff != null) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.LEG, setOff);
        }
        target = start;
        NavResult r = drive("return to the start point", start);
        target = null;
        if (r.arrived()) {
            atStart = true;
            int[] counts = answer("the round's end", planning.roundEnded());
            core.timeline().add(core.simMillis(), kbh.util.EventKind.BACK_AT_START, setting.words().backAtStart(start,
                    r.localizationError(), counts[0], counts[1], counts[2]));
        } else if (!core.halting()) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not return to " + start.name() + ": "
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

    /**
     * The one leg sequence of every change of location (a visit, a step of a cancellation procedure): said on the
     * timeline, driven as a command, and recorded for the Memory Manager, the one place a leg is recorded.
     *
     * @param serving the requests the leg is for (the first is named on the timeline)
     */
    private NavResult driveLeg(Place place, String behaviour, String purposes, boolean again,
            java.util.List<Long> serving) {
        long requestId = serving.get(0);
        leg++;
        activity = "going to " + place.label() + " to " + purposes;
        core.timeline().add(core.simMillis(), kbh.util.EventKind.LEG, setting.words().leg(leg, place, again, purposes),
                requestId);
        target = place;
        String from = lastPlace;
        double planned = plannedMetres(place);
        NavResult r = drive(behaviour, place);
        target = null;
        planning.memory().recorder().leg(serving, new Experience.Leg(from, place.name(), planned, r.pathLength(),
                Math.round(r.startTime() * 1000), Math.round(r.endTime() * 1000),
                r.outcome().name().toLowerCase(Locale.ROOT)));
        return r;
    }

    @Override
    public TaskOutcome changeLocation(Visit visit, String purposes) {
        Optional<Place> found = world.findPlace(visit.place());
        if (found.isEmpty()) {
            return TaskOutcome.failed("the world has no place named " + visit.place());
        }
        Place place = found.get();
        java.util.Set<Long> serving = new java.util.HashSet<>();
        visit.tasks().forEach(t -> serving.add(t.requestId()));
        if (core.halting() || !setOff(serving)) {
            // Everyone the leg was for was cancelled as it was about to begin: wait for the plan without them.
            answer("the plan without the cancelled requests", planning.settle());
            return new TaskOutcome(false, true, "called off before the leg to " + visit.place());
        }
        visitUnderWay = visit;
        NavResult r = driveLeg(place, "change location to " + place.label(), purposes, visit.again(),
                visit.tasks().stream().map(kbh.service.TaskRef::requestId).distinct().toList());
        return outcome(visit, place, r);
    }

    /** @return how the change of location ended, said on the timeline; at the place, after any hand-over wait */
    private TaskOutcome outcome(Visit visit, Place place, NavResult r) {
        long requestId = visit.tasks().get(0).requestId();
        if (r.outcome() == NavOutcome.ABORTED) {
            activity = "stopped on the way to " + place.label() + ": " + (stoppedBy == null ? "the leg was called off"
                    : "interrupted by " + stoppedBy);
            return new TaskOutcome(false, true, "called off on the way to " + visit.place()
                    + (stoppedBy == null ? "" : " (interrupted by " + stoppedBy + ")"));
        }
        if (r.arrived()) {
            String text = setting.words().arrived(place, r.localizationError());
            if (text != null) {
                core.timeline().add(core.simMillis(), kbh.util.EventKind.ARRIVED, text, requestId);
            }
            TaskOutcome there = new TaskOutcome(true, false, String.format(Locale.ROOT,
                    "arrived and localized %.2f m from %s", r.localizationError(), visit.place()));
            return confirmHandOvers ? awaitConfirmations(visit, place, there) : there;
        }
        core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not reach " + place.label() + ": "
                + r.reason(), requestId);
        return TaskOutcome.failed(r.outcome().name().toLowerCase(Locale.ROOT) + " on the way to " + visit.place()
                + ": " + r.reason());
    }

    /**
     * Stands at the place until every hand-over of the visit is confirmed (received ID), or the time the
     * Policy-Base gives it has run out, or its request was withdrawn; the world goes on stepping meanwhile.
     *
     * @return the outcome, naming the requests whose hand-over nobody confirmed in time
     */
    private TaskOutcome awaitConfirmations(Visit visit, Place place, TaskOutcome there) {
        java.util.Map<Long, Double> waits = planning.handOverWaits(visit, this);
        if (waits.isEmpty() || core.halting()) {
            return there;
        }
        double start = controller.sim().time();
        double longest = 0;
        for (var w : waits.entrySet()) {
            handOvers.open(w.getKey());
            longest = Math.max(longest, w.getValue());
            core.timeline().add(core.simMillis(), kbh.util.EventKind.HANDOVER_WAIT, String.format(Locale.ROOT,
                    "At %s: waiting up to %.0f s for the hand-over of request %d to be confirmed (received %d)",
                    visit.place(), w.getValue(), w.getKey(), w.getKey()), w.getKey());
        }
        activity = "waiting at " + place.label() + " for a hand-over to be confirmed (received "
                + waits.keySet().stream().map(String::valueOf).collect(java.util.stream.Collectors.joining(", ")) + ")";
        core.behaviors().run(new StandCommand(controller, "wait at " + place.label() + " for a hand-over", longest,
                () -> waits.entrySet().stream().allMatch(w -> handOvers.confirmed(w.getKey())
                        || !planning.isOutstanding(w.getKey()) || controller.sim().time() - start >= w.getValue())));
        java.util.Set<Long> unconfirmed = new java.util.LinkedHashSet<>();
        for (var w : waits.entrySet()) {
            long id = w.getKey();
            if (!handOvers.confirmed(id) && planning.isOutstanding(id) && !core.halting()) {
                unconfirmed.add(id);
                core.timeline().add(core.simMillis(), kbh.util.EventKind.HANDOVER_TIMEOUT, String.format(Locale.ROOT,
                        "No confirmation of the hand-over of request %d within %.0f s", id, w.getValue()), id);
            }
        }
        handOvers.closeAll();
        return there.withUnconfirmed(unconfirmed);
    }

    /**
     * One step of a request's cancellation procedure: the robot takes the person or the goods it carries for a
     * request that ended early where the Policy-Base says, and the timeline says what became of them.
     */
    private void runBreakOff(Planning.BreakOff b) {
        if (core.halting()) {
            return;
        }
        Setting.BreakOffStep step = b.step();
        core.timeline().add(core.simMillis(), kbh.util.EventKind.CANCELLATION_PROCEDURE, "Cancellation procedure of request "
                + b.requestId() + ": " + step.purpose(), b.requestId());
        Optional<Place> found = world.findPlace(step.place());
        if (found.isEmpty()) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not " + step.purpose() + ": the world has no"
                    + " place named " + step.place(), b.requestId());
            return;
        }
        Place place = found.get();
        NavResult r = driveLeg(place, "cancellation procedure to " + place.label(), step.purpose(), false,
                java.util.List.of(b.requestId()));
        if (r.arrived()) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.CANCELLATION_DONE, "At " + place.name() + ": " + step.outcome()
                    + " (request " + b.requestId() + ")", b.requestId());
        } else if (!core.halting()) {
            core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not reach " + place.label() + " to "
                    + step.purpose() + ": " + r.reason(), b.requestId());
        }
    }
}
