package kbh.supervisor;

import kbh.util.Timeline;
import java.util.concurrent.CompletableFuture;
import java.util.function.LongSupplier;

/**
 * The emergency brake thread of Fig. 5.3.3-2, the Behavior Coordinator's
 * emergency stop: on a brake command it halts the robot at once (the
 * Controller zeroes the drive from the next physics step) and moves the
 * supervisor to BRAKED; on release it resumes IN_SERVICE. Collision
 * avoidance with walking people is the Controller's own local control;
 * this thread serves explicit stops, faults and shut-down.
 */
final class EmergencyBrakeThread extends InboxThread<EmergencyBrakeThread.Command> {
    record Command(boolean brake, String reason, CompletableFuture<Boolean> done) {
    }

    private final BehaviorCoordinator behaviors;
    private final StateMachine states;
    private final Timeline timeline;
    private final LongSupplier simMillis;

    EmergencyBrakeThread(BehaviorCoordinator behaviors, StateMachine states, Timeline timeline, LongSupplier simMillis) {
        super("emergency-brake");
        this.behaviors = behaviors;
        this.states = states;
        this.timeline = timeline;
        this.simMillis = simMillis;
    }

    /** @return completes true when braked, false when the supervisor was not in service */
    CompletableFuture<Boolean> brake(String reason) {
        CompletableFuture<Boolean> done = new CompletableFuture<>();
        post(new Command(true, reason, done));
        return done;
    }

    /** @return completes true when released, false when it was not braked */
    CompletableFuture<Boolean> release(String reason) {
        CompletableFuture<Boolean> done = new CompletableFuture<>();
        post(new Command(false, reason, done));
        return done;
    }

    /** Halts the robot from the calling thread too, for faults: the brake must not wait for a queue. */
    void haltNow() {
        behaviors.emergencyStop();
    }

    @Override
    protected void abandon(Command c) {
        c.done().complete(false);
    }

    @Override
    protected void handle(Command c) {
        if (c.brake()) {
            behaviors.emergencyStop();
            boolean moved = states.brakeIfInService();
            if (moved) {
                timeline.add(simMillis.getAsLong(), kbh.util.EventKind.BRAKED, "Emergency brake: " + c.reason());
            }
            c.done().complete(moved);
        } else {
            boolean moved = states.resumeIfBraked();
            if (moved) {
                behaviors.release();
                timeline.add(simMillis.getAsLong(), kbh.util.EventKind.RELEASED, "Brake released: " + c.reason());
            }
            c.done().complete(moved);
        }
    }
}
