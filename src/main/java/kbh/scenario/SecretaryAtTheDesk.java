package kbh.scenario;

import java.util.List;
import java.util.concurrent.CompletionException;
import java.util.function.Consumer;
import kbh.controller.StepObserver;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.service.MissionResult;
import kbh.sim.SimWorld;
import kbh.supervisor.OfficeSupervisor;

/**
 * Plays the office scenario's secretary into the office's Executive
 * Supervisor at the scripted start time, on the robot controller thread after
 * a physics step: she enters the objects, schedules and starts the round,
 * waiting for each step to be taken, so the same scenario always gives the
 * same timeline (planning takes no simulated time).
 */
final class SecretaryAtTheDesk implements StepObserver {
    private final long startMillis;
    private final OfficeSupervisor supervisor;
    private final List<DeliveryObject> objects;
    private final Consumer<MissionResult> whenDone;
    private final Consumer<String> whenRefused;
    private boolean played;

    /**
     * @param whenDone told, on the robot controller thread, what the round achieved
     * @param whenRefused told the Policy-Base's reason when the plan is refused before the robot moves
     */
    SecretaryAtTheDesk(long startMillis, OfficeSupervisor supervisor, List<DeliveryObject> objects,
            Consumer<MissionResult> whenDone, Consumer<String> whenRefused) {
        this.startMillis = startMillis;
        this.supervisor = supervisor;
        this.objects = List.copyOf(objects);
        this.whenDone = whenDone;
        this.whenRefused = whenRefused;
    }

    @Override
    public void afterStep(SimWorld sim) {
        long now = Math.round(sim.time() * 1000);
        if (played || now < startMillis) {
            return;
        }
        played = true;
        for (DeliveryObject o : objects) {
            supervisor.request(o).join();
        }
        supervisor.timeline().add(now, "request", "The secretary requests the delivery of " + objects.size()
                + " object(s)");
        DeliveryPlan plan;
        try {
            plan = supervisor.schedule().join();
        } catch (CompletionException e) {
            // A policy that fails or runs too long: the robot is braked at the desk and the run says why.
            String why = e.getCause() == null ? e.toString() : e.getCause().getMessage();
            supervisor.brake("the KB Planner failed: " + why).join();
            whenDone.accept(new MissionResult(List.of("failed: " + why), objects));
            return;
        }
        if (!plan.valid()) {
            whenRefused.accept(plan.reason());
        } else if (supervisor.startRound(whenDone).isEmpty()) {
            throw new IllegalStateException("the planned round did not start");
        }
    }
}
