package kbh.supervisor;

import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.office.DeliveryObject;
import kbh.service.MissionResult;
import kbh.service.OfficeDeliveryMission;
import kbh.world.Place;

/**
 * What the office's robot controller thread runs: the delivery round the
 * secretary started, if any (the Service Coordinator's loop of section
 * 5.2.1), else nothing. A round that fails brakes the supervisor and its
 * objects wait again; nothing accepted is dropped.
 */
final class OfficeRound implements ServiceLoop {
    private record Pending(List<DeliveryObject> objects, Consumer<MissionResult> whenDone) {
    }

    private final SupervisorCore core;
    private final KBPlanner kb;
    private final String startPoint;
    private final Consumer<List<DeliveryObject>> waitAgain;
    private final AtomicReference<Pending> pending = new AtomicReference<>();
    private volatile List<DeliveryObject> objects = List.of();
    private volatile OfficeDeliveryMission mission;

    /** @param waitAgain puts objects back at the head of the waiting list (re-scheduled, or of a failed round) */
    OfficeRound(SupervisorCore core, KBPlanner kb, String startPoint, Consumer<List<DeliveryObject>> waitAgain) {
        this.core = core;
        this.kb = kb;
        this.startPoint = startPoint;
        this.waitAgain = waitAgain;
    }

    /** Hands a round to the robot controller thread; the robot must not be out already. */
    synchronized void start(List<DeliveryObject> round, Consumer<MissionResult> whenDone) {
        if (underWay()) {
            throw new IllegalStateException("the robot is already out on a round");
        }
        objects = List.copyOf(round);
        pending.set(new Pending(objects, whenDone));
    }

    /** @return true from {@link #start} until the round's result was handed over */
    boolean underWay() {
        return !objects.isEmpty();
    }

    /** @return the objects of the round under way, or none */
    List<DeliveryObject> objects() {
        return objects;
    }

    @Override
    public boolean runNext() {
        Pending p = pending.getAndSet(null);
        if (p == null) {
            return false;
        }
        Controller controller = core.controller();
        MissionResult result;
        try {
            mission = new OfficeDeliveryMission(kb, place -> core.drive("deliver objects: go to " + place.label(),
                    () -> controller.goTo(place)), controller.sim().model(), core.timeline(), core::simMillis);
            result = mission.run(p.objects());
        } catch (RuntimeException e) {
            // A policy that fails or runs too long, a plan the world cannot carry out: brake, say so, keep the objects.
            core.fault(e.getMessage() + " (release the brake, then start the round again)");
            result = new MissionResult(List.of("failed: " + e.getMessage()), p.objects());
        } finally {
            mission = null;
        }
        waitAgain.accept(result.rescheduled());
        try {
            p.whenDone().accept(result);
        } finally {
            objects = List.of();
        }
        return true;
    }

    @Override
    public String activity() {
        OfficeDeliveryMission m = mission;
        if (m != null) {
            return m.activity();
        }
        return underWay() ? "setting off on a round" : "at " + startPoint + ", waiting for requests";
    }

    @Override
    public Place target() {
        OfficeDeliveryMission m = mission;
        return m == null ? null : m.target();
    }
}
