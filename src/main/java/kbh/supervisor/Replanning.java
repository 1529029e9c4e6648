package kbh.supervisor;

import java.util.List;
import java.util.concurrent.CompletableFuture;
import kbh.service.Visit;

/**
 * How the robot re-plans, chosen once from the Task-Procedure Base's replanning/1 (the setting's
 * {@link Setting#plansRounds()}): the one place that knows the difference between the two mechanisms, so the
 * supervisor's classes ask this object instead of forking on a flag.
 */
abstract class Replanning {
    /** @return the mechanism of a setting */
    static Replanning of(Setting setting) {
        return setting.plansRounds() ? new InRounds() : new AtTaskBoundaries();
    }

    /** @return true for rounds (the office's 5.2: plan at the start point, requests made while out wait) */
    abstract boolean rounds();

    /** After the execution-time policies of a visit (planner thread). */
    abstract void afterArrival(Planning p, Visit visit);

    /** @return true when a request accepted while the robot serves changes the plan it drives now */
    abstract boolean acceptanceChangesTheDrive();

    /** @return the visits the robot works through: the round's, or the plan in force's */
    abstract List<Visit> worked(Planning p);

    /** @return what the activation line adds after "Executive Supervisor in service" */
    abstract String activation(Setting setting);

    /** @return true when the robot's service loop starts at activation (it waits at its start for a round) */
    abstract boolean startsAtActivation();

    /** Start Service. @return completes with null when started, or with why nothing started */
    abstract CompletableFuture<String> start(Planning planning, SupervisorCore core);

    /** The thesis's hospital (5.3): the plan in force is asked again at every task boundary. */
    static final class AtTaskBoundaries extends Replanning {
        @Override
        boolean rounds() {
            return false;
        }

        @Override
        void afterArrival(Planning p, Visit visit) {
            p.replanNow("visit to " + visit.place());
        }

        @Override
        boolean acceptanceChangesTheDrive() {
            return true;
        }

        @Override
        List<Visit> worked(Planning p) {
            return p.inForce().visits();
        }

        @Override
        String activation(Setting setting) {
            return "";
        }

        @Override
        boolean startsAtActivation() {
            return false;
        }

        @Override
        CompletableFuture<String> start(Planning planning, SupervisorCore core) {
            return planning.showBeforeStart().thenApply(shown -> {
                core.startService(() -> core.timeline().add(core.simMillis(), kbh.util.EventKind.START,
                        "Start Service: the robot begins the service loop"));
                return null;
            });
        }
    }

    /** The thesis's office (5.2): the requests that wait go out on a round; the plan is made at the start point. */
    static final class InRounds extends Replanning {
        @Override
        boolean rounds() {
            return true;
        }

        @Override
        void afterArrival(Planning p, Visit visit) {
            p.publish(); // the round's plan stands until the robot is back at its start
        }

        @Override
        boolean acceptanceChangesTheDrive() {
            return false; // a request made while the robot is out waits for the next round
        }

        @Override
        List<Visit> worked(Planning p) {
            return p.round().visits();
        }

        @Override
        String activation(Setting setting) {
            return " at " + setting.startPoint().name();
        }

        @Override
        boolean startsAtActivation() {
            return true;
        }

        @Override
        CompletableFuture<String> start(Planning planning, SupervisorCore core) {
            return planning.startRound();
        }
    }
}
