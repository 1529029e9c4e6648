package kbh.supervisor;

import java.util.Locale;
import java.util.Optional;
import kbh.controller.Controller;
import kbh.controller.NavOutcome;
import kbh.controller.NavResult;
import kbh.memory.Experience;
import kbh.service.ServiceCoordinator;
import kbh.service.Command;
import kbh.service.TaskOutcome;
import kbh.service.Visit;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * What the robot controller thread runs in every setting, one tick at a
 * time: the Service Coordinator's loop visit by visit, each visit, each step
 * of a cancellation procedure and the return to the start point a command
 * ({@link VisitCommand}, {@link BreakOffCommand}, {@link ReturnCommand}) whose
 * parts (a leg, a wait at a place, a question to the planner thread) go
 * through the Behavior Coordinator. Called only on the robot controller
 * thread, but for {@link #abortIfNobodyLeft} and {@link #interruptDriving},
 * which the planner thread calls.
 */
final class ServiceLoop {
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
    /** The piece of work under way (a visit, a step of a cancellation procedure, the return), or null. */
    private Command work;

    ServiceLoop(SupervisorCore core, Setting setting, Planning planning) {
        this.core = core;
        this.setting = setting;
        this.planning = planning;
        this.controller = core.controller();
        this.world = controller.sim().model();
        this.coordinator = new ServiceCoordinator(planning, core.timeline(), core::simMillis,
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
     * One tick of the robot's work: the piece under way, or the next one begun (with no physics step between two
     * pieces, as the thesis's loop goes from one visit to the next).
     *
     * @return false when there is nothing to do and the robot waits at its start
     */
    boolean tick() {
        if (work == null) {
            work = next();
            if (work == null) {
                return false;
            }
        }
        if (work.execute() == Command.Tick.DONE) {
            // A round ended at the start leaves the robot waiting there this very tick.
            boolean atStartNow = work instanceof EndRoundCommand;
            work = null;
            return !atStartNow;
        }
        return true;
    }

    /** @return true while a piece of work is under way: it is ticked to its end, whatever the state */
    boolean busy() {
        return work != null;
    }

    /** @return the next piece of work, or null when the robot waits at its start */
    private Command next() {
        Planning.BreakOff breakOff = planning.nextBreakOff();
        if (breakOff != null) {
            atStart = false;
            return new BreakOffCommand(breakOff);
        }
        Visit visit = coordinator.beginNextVisit();
        if (visit != null) {
            atStart = false;
            return new VisitCommand(visit);
        }
        if (!atStart) {
            return new ReturnCommand();
        }
        if (planning.roundAway()) {
            // Every request of the round was withdrawn before the robot set off.
            return new EndRoundCommand();
        }
        activity = "at the start point, " + setting.startPoint().label() + ", waiting for requests";
        return null;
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

    // ---- the parts of a piece of work, each ticked through the Behavior Coordinator

    /** A part of a piece of work: ticked until it is done. */
    private interface Part {
        Command.Tick tick();
    }

    /** A command run as a part, through the arbiter: started at its first tick. */
    private final class Run implements Part {
        private final Command command;
        private boolean started;

        Run(Command command) {
            this.command = command;
        }

        @Override
        public Command.Tick tick() {
            if (!started) {
                started = true;
                core.behaviors().start(command);
            }
            return core.behaviors().tick();
        }
    }

    /** A leg to a place: driven as a command, with what the robot knows about where it is kept up to date. */
    private final class Drive implements Part {
        private final Place place;
        private final Run run;
        private final DriveCommand leg;
        private boolean begun;
        NavResult result;
        String stoppedBy;

        Drive(String behaviour, Place place) {
            this.place = place;
            this.leg = new DriveCommand(controller, behaviour, place);
            this.run = new Run(leg);
        }

        @Override
        public Command.Tick tick() {
            if (!begun) {
                begun = true;
                underWay = new LegUnderWay(lastPlace, place.name(), core.simMillis());
            }
            Command.Tick t = run.tick();
            if (t != Command.Tick.DONE) {
                return t;
            }
            result = leg.result();
            stoppedBy = leg.stoppedBy();
            underWay = null;
            lastPlace = result.arrived() ? place.name() : null;
            synchronized (ServiceLoop.this) {
                drivingFor = java.util.Set.of();
                if (!core.halting()) {
                    core.behaviors().forgetInterruption(); // a cancel that came as the leg ended is not for the next
                }
            }
            return t;
        }
    }

    /**
     * The one leg sequence of every change of location (a visit, a step of a cancellation procedure): said on the
     * timeline and driven as a command; {@link #record} is the one place a leg is recorded for the Memory Manager.
     */
    private final class LegTo implements Part {
        private final Place place;
        private final String purposes;
        private final boolean again;
        private final java.util.List<Long> serving;
        private final Drive drive;
        private String from;
        private double planned;
        private boolean said;

        /** @param serving the requests the leg is for (the first is named on the timeline) */
        LegTo(Place place, String behaviour, String purposes, boolean again, java.util.List<Long> serving) {
            this.place = place;
            this.purposes = purposes;
            this.again = again;
            this.serving = serving;
            this.drive = new Drive(behaviour, place);
        }

        @Override
        public Command.Tick tick() {
            if (!said) {
                said = true;
                leg++;
                activity = "going to " + place.label() + " to " + purposes;
                core.timeline().add(core.simMillis(), kbh.util.EventKind.LEG, setting.words().leg(leg, place, again,
                        purposes), serving.get(0));
                target = place;
                from = lastPlace;
                planned = plannedMetres(place);
            }
            Command.Tick t = drive.tick();
            if (t == Command.Tick.DONE) {
                target = null;
            }
            return t;
        }

        /** Records the leg driven for the Memory Manager: a visit's once its hand-overs were waited for. */
        void record() {
            NavResult r = drive.result;
            planning.memory().recorder().leg(serving, new Experience.Leg(from, place.name(), planned,
                    r.pathLength(), Math.round(r.startTime() * 1000), Math.round(r.endTime() * 1000),
                    r.outcome().name().toLowerCase(Locale.ROOT)));
        }
    }

    /** A question to the planner thread, its answer picked up on a later tick, and what is done with it. */
    private final class Question<T> implements Part {
        private final AnswerCommand<T> asked;
        private final Run run;
        private final java.util.function.Consumer<T> then;
        private final java.util.function.Function<Throwable, T> otherwise;

        Question(String what, java.util.concurrent.CompletableFuture<T> question, java.util.function.Consumer<T> then) {
            this(what, question, then, null);
        }

        /** @param otherwise the answer in place of a failure to answer; null lets the failure end the thread */
        Question(String what, java.util.concurrent.CompletableFuture<T> question, java.util.function.Consumer<T> then,
                java.util.function.Function<Throwable, T> otherwise) {
            this.asked = new AnswerCommand<>(what, question);
            this.run = new Run(asked);
            this.then = then;
            this.otherwise = otherwise;
        }

        @Override
        public Command.Tick tick() {
            Command.Tick t = run.tick();
            if (t == Command.Tick.DONE) {
                T answer;
                try {
                    answer = asked.answer();
                } catch (java.util.concurrent.CompletionException e) {
                    if (otherwise == null) {
                        throw e;
                    }
                    answer = otherwise.apply(e);
                }
                then.accept(answer);
            }
            return t;
        }
    }

    /**
     * At the start with a round away and nothing left of it (every request was withdrawn before the robot set off):
     * the round is ended on the planner thread, and the robot goes on waiting there.
     */
    private final class EndRoundCommand extends Pieces {
        private boolean asked;

        @Override
        public String name() {
            return "the end of a round with nothing left";
        }

        @Override
        Part nextPart() {
            if (asked) {
                return null;
            }
            asked = true;
            return new Question<>(name(), planning.endRoundIfNothingLeft(), v -> activity = "at the start point, "
                    + setting.startPoint().label() + ", waiting for requests");
        }
    }

    /** A piece of work made of parts, one after another; a part that ends lets the next begin in the same tick. */
    private abstract class Pieces implements Command {
        private Part part;

        /** @return the next part, or null when the piece is done (what happens between parts is done here) */
        abstract Part nextPart();

        @Override
        public java.util.Set<Resource> requirements() {
            return java.util.Set.of(); // its parts hold the drive base while they need it
        }

        @Override
        public Command.Tick execute() {
            while (true) {
                if (part == null) {
                    part = nextPart();
                    if (part == null) {
                        return Command.Tick.DONE;
                    }
                }
                Command.Tick t = part.tick();
                if (t != Command.Tick.DONE) {
                    return t;
                }
                part = null;
            }
        }
    }

    /** Where a visit stands: each phase's part ends before the next phase begins. */
    private enum Phase {
        /** The leg there is to be driven, or called off. */
        SET_OFF,
        /** The leg has ended: the hand-over waits are asked, when the robot waits for confirmations. */
        LEG_DRIVEN,
        /** The waits are known: the robot stands for them. */
        WAITS_KNOWN,
        /** The stand has ended: who confirmed nothing is said. */
        STOOD,
        /** The Policy-Base's outcome of each task is asked. */
        OUTCOME,
        OVER
    }

    /** One visit of the plan: the leg there, the hand-overs' confirmations, the Policy-Base's outcome of each task. */
    private final class VisitCommand extends Pieces {
        private final Visit visit;
        private Phase phase = Phase.SET_OFF;
        private Place place;
        private LegTo legTo;
        private TaskOutcome how;
        private java.util.Map<Long, Double> waits;
        private double waitStart;

        VisitCommand(Visit visit) {
            this.visit = visit;
        }

        @Override
        public String name() {
            return "visit " + visit.place();
        }

        @Override
        Part nextPart() {
            return switch (phase) {
                case SET_OFF -> legThere();
                case LEG_DRIVEN -> legDriven();
                case WAITS_KNOWN -> waitsKnown();
                case STOOD -> {
                    how = confirmations(how);
                    yield then(Phase.OUTCOME);
                }
                case OUTCOME -> outcomeAsked();
                case OVER -> {
                    visitUnderWay = null;
                    yield null;
                }
            };
        }

        /** @return the next phase's part, begun in the same tick */
        private Part then(Phase next) {
            phase = next;
            return nextPart();
        }

        /** @return the leg to the place, or what replaces it when it cannot be driven */
        private Part legThere() {
            Optional<Place> found = world.findPlace(visit.place());
            if (found.isEmpty()) {
                how = TaskOutcome.failed("the world has no place named " + visit.place());
                return then(Phase.OUTCOME);
            }
            place = found.get();
            java.util.Set<Long> serving = new java.util.HashSet<>();
            visit.tasks().forEach(t -> serving.add(t.requestId()));
            phase = Phase.OUTCOME;
            if (core.halting() || !ServiceLoop.this.setOff(serving)) {
                // Everyone the leg was for was cancelled as it was about to begin: wait for the plan without them.
                return new Question<>("the plan without the cancelled requests", planning.settle(),
                        v -> how = new TaskOutcome(false, true, "called off before the leg to " + visit.place()));
            }
            visitUnderWay = visit;
            legTo = new LegTo(place, "change location to " + place.label(), coordinator.purposes(visit),
                    visit.again(), visit.tasks().stream().map(kbh.service.TaskRef::requestId).distinct().toList());
            phase = Phase.LEG_DRIVEN;
            return legTo;
        }

        /** @return the question of the hand-over waits, when the robot got there and waits for confirmations */
        private Part legDriven() {
            how = outcome(visit, place, legTo.drive.result, legTo.drive.stoppedBy);
            if (!how.arrived() || !confirmHandOvers) {
                return then(Phase.OUTCOME);
            }
            phase = Phase.WAITS_KNOWN;
            return new Question<>("the hand-over waits", planning.handOverWaits(visit), w -> waits = w,
                    planning::noHandOverWaits);
        }

        /** @return the stand at the place, when the Policy-Base gives any hand-over a wait */
        private Part waitsKnown() {
            if (waits == null || waits.isEmpty() || core.halting()) {
                return then(Phase.OUTCOME);
            }
            phase = Phase.STOOD;
            return stand();
        }

        /** @return the question of the Policy-Base's outcome of each task, unless the visit was called off */
        private Part outcomeAsked() {
            if (legTo != null) {
                legTo.record();
            }
            if (how.aborted()) {
                coordinator.calledOff(visit);
                return then(Phase.OVER);
            }
            phase = Phase.OVER;
            return new Question<>("the arrival's outcome", planning.arrived(visit, how),
                    results -> coordinator.arrived(visit, how, results));
        }

        /**
         * Stands at the place until every hand-over of the visit is confirmed (received ID), or the time the
         * Policy-Base gives it has run out, or its request was withdrawn; the world goes on stepping meanwhile.
         */
        private Part stand() {
            waitStart = controller.sim().time();
            double longest = 0;
            for (var w : waits.entrySet()) {
                handOvers.open(w.getKey());
                longest = Math.max(longest, w.getValue());
                core.timeline().add(core.simMillis(), kbh.util.EventKind.HANDOVER_WAIT, String.format(Locale.ROOT,
                        "At %s: waiting up to %.0f s for the hand-over of request %d to be confirmed (received %d)",
                        visit.place(), w.getValue(), w.getKey(), w.getKey()), w.getKey());
            }
            activity = "waiting at " + place.label() + " for a hand-over to be confirmed (received "
                    + waits.keySet().stream().map(String::valueOf).collect(java.util.stream.Collectors.joining(", "))
                    + ")";
            return new Run(new StandCommand(controller, "wait at " + place.label() + " for a hand-over", longest,
                    () -> waits.entrySet().stream().allMatch(w -> handOvers.confirmed(w.getKey())
                            || !planning.isOutstanding(w.getKey())
                            || controller.sim().time() - waitStart >= w.getValue())));
        }

        /** @return the outcome, naming the requests whose hand-over nobody confirmed in time */
        private TaskOutcome confirmations(TaskOutcome there) {
            java.util.Set<Long> unconfirmed = new java.util.LinkedHashSet<>();
            for (var w : waits.entrySet()) {
                long id = w.getKey();
                if (!handOvers.confirmed(id) && planning.isOutstanding(id) && !core.halting()) {
                    unconfirmed.add(id);
                    core.timeline().add(core.simMillis(), kbh.util.EventKind.HANDOVER_TIMEOUT, String.format(
                            Locale.ROOT, "No confirmation of the hand-over of request %d within %.0f s", id,
                            w.getValue()), id);
                }
            }
            handOvers.closeAll();
            return there.withUnconfirmed(unconfirmed);
        }
    }

    /** @return how the change of location ended, said on the timeline */
    private TaskOutcome outcome(Visit visit, Place place, NavResult r, String stoppedBy) {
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
            return new TaskOutcome(true, false, String.format(Locale.ROOT, "arrived and localized %.2f m from %s",
                    r.localizationError(), visit.place()));
        }
        core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not reach " + place.label() + ": "
                + r.reason(), requestId);
        return TaskOutcome.failed(r.outcome().name().toLowerCase(Locale.ROOT) + " on the way to " + visit.place()
                + ": " + r.reason());
    }

    /**
     * One step of a request's cancellation procedure: the robot takes the person or the goods it carries for a
     * request that ended early where the Policy-Base says, and the timeline says what became of them.
     */
    private final class BreakOffCommand extends Pieces {
        private final Planning.BreakOff b;
        private boolean driven;
        private LegTo legTo;

        BreakOffCommand(Planning.BreakOff b) {
            this.b = b;
        }

        @Override
        public String name() {
            return "cancellation procedure of request " + b.requestId();
        }

        @Override
        Part nextPart() {
            if (legTo != null) {
                legTo.record();
                said(legTo.drive.result);
                return null;
            }
            if (driven || core.halting()) {
                return null;
            }
            driven = true;
            Setting.BreakOffStep step = b.step();
            core.timeline().add(core.simMillis(), kbh.util.EventKind.CANCELLATION_PROCEDURE, "Cancellation procedure"
                    + " of request " + b.requestId() + ": " + step.purpose(), b.requestId());
            Optional<Place> found = world.findPlace(step.place());
            if (found.isEmpty()) {
                core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not " + step.purpose()
                        + ": the world has no place named " + step.place(), b.requestId());
                return null;
            }
            Place place = found.get();
            legTo = new LegTo(place, "cancellation procedure to " + place.label(), step.purpose(), false,
                    java.util.List.of(b.requestId()));
            return legTo;
        }

        private void said(NavResult r) {
            Setting.BreakOffStep step = b.step();
            if (r.arrived()) {
                core.timeline().add(core.simMillis(), kbh.util.EventKind.CANCELLATION_DONE, "At " + legTo.place.name()
                        + ": " + step.outcome() + " (request " + b.requestId() + ")", b.requestId());
            } else if (!core.halting()) {
                core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not reach "
                        + legTo.place.label() + " to " + step.purpose() + ": " + r.reason(), b.requestId());
            }
        }
    }

    /** The return to the start point when the plan is done, and the end of the round there. */
    private final class ReturnCommand extends Pieces {
        private final Place start = setting.startPoint();
        private int step;
        private Drive drive;

        @Override
        public String name() {
            return "return to the start point";
        }

        @Override
        Part nextPart() {
            switch (step++) {
                case 0 -> {
                    if (core.halting()) {
                        return null;
                    }
                    activity = "returning to the start point, " + start.label();
                    String setOff = setting.words().returning(start);
                    if (setOff != null) {
                        core.timeline().add(core.simMillis(), kbh.util.EventKind.LEG, setOff);
                    }
                    target = start;
                    drive = new Drive("return to the start point", start);
                    return drive;
                }
                case 1 -> {
                    target = null;
                    NavResult r = drive.result;
                    if (r.arrived()) {
                        atStart = true;
                        return new Question<>("the round's end", planning.roundEnded(), counts -> core.timeline().add(
                                core.simMillis(), kbh.util.EventKind.BACK_AT_START, setting.words().backAtStart(start,
                                        r.localizationError(), counts[0], counts[1], counts[2])));
                    }
                    if (!core.halting()) {
                        core.timeline().add(core.simMillis(), kbh.util.EventKind.NAV_FAILED, "Could not return to "
                                + start.name() + ": " + r.reason());
                        core.fault("the robot cannot reach its start point: " + r.reason());
                    }
                    return null;
                }
                default -> {
                    return null;
                }
            }
        }
    }
}
