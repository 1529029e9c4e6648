package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import kbh.controller.Controller;
import kbh.controller.NavOutcome;
import kbh.service.Command;
import kbh.sim.SimWorld;
import kbh.util.KbhHome;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** The Behavior Coordinator: the one arbiter that runs ticked commands on the drive base, in a real world. */
@Timeout(60)
class BehaviorCoordinatorTest {
    private final WorldModel world = WorldModel.load(KbhHome.worlds().resolve("hospital.world"));
    private final Controller controller = new Controller(new SimWorld(world, false));
    private final BehaviorCoordinator arbiter = new BehaviorCoordinator(controller);

    /** Ticks a command to its end through the arbiter, as the robot controller thread does. */
    private void run(Command c) {
        arbiter.start(c);
        while (arbiter.tick() != Command.Tick.DONE) {
            // a command waiting for an answer takes no step; look again
        }
    }

    private Place place(String name) {
        return world.findPlace(name).orElseThrow();
    }

    @Test
    void aLegIsTickedToItsPlaceOneStepATick() {
        double t0 = controller.sim().time();
        DriveCommand leg = new DriveCommand(controller, "change location to Doctors Room", place("doctorsRoom"));
        run(leg);
        assertEquals(NavOutcome.ARRIVED, leg.result().outcome(), leg.result().reason());
        assertNull(leg.stoppedBy());
        assertTrue(controller.sim().time() > t0 + 5, "the world stepped while the leg was ticked");
        assertNull(arbiter.holder(), "the drive base is free once the leg has ended");
    }

    /** A command as the arbiter sees it, with something done before one of its ticks. */
    private static Command before(Command c, int tick, Runnable then) {
        return new Command() {
            private int ticks;

            @Override
            public String name() {
                return c.name();
            }

            @Override
            public java.util.Set<Resource> requirements() {
                return c.requirements();
            }

            @Override
            public void initialize() {
                c.initialize();
            }

            @Override
            public Tick execute() {
                if (++ticks == tick) {
                    then.run();
                }
                return c.execute();
            }

            @Override
            public void end(boolean interrupted, String by) {
                c.end(interrupted, by);
            }
        };
    }

    @Test
    void anInterruptedLegEndsAtItsNextTickAndLearnsByWhom() {
        List<String> heldBy = new ArrayList<>();
        DriveCommand leg = new DriveCommand(controller, "change location to VIP Cabin", place("vipCabin"));
        run(before(leg, 50, () -> {
            heldBy.add(arbiter.holder());
            arbiter.interrupt("request 3"); // as the planner thread does when request 3 preempts the leg
        }));
        assertEquals(List.of("change location to VIP Cabin"), heldBy);
        assertEquals(NavOutcome.ABORTED, leg.result().outcome());
        assertEquals("request 3", leg.stoppedBy());
    }

    @Test
    void twoCommandsNeverHoldTheDriveBaseAtOnce() {
        StandCommand inner = new StandCommand(controller, "wait at Female Ward", 1, () -> false);
        StandCommand outer = new StandCommand(controller, "wait at Nurses Room", 1, () -> false);
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> run(before(outer, 1, () -> run(inner)))); // a wiring bug: the base is held
        assertTrue(e.getMessage().contains("'wait at Nurses Room' runs"), e.getMessage());
        assertNull(arbiter.holder());
    }

    @Test
    void anAnswerIsPickedUpOnALaterTickWithoutAStep() {
        CompletableFuture<String> question = new CompletableFuture<>();
        double t0 = controller.sim().time();
        AnswerCommand<String> a = new AnswerCommand<>("the arrival's outcome", question);
        // Answered on another thread once the first tick has found no answer.
        run(before(a, 2, () -> new Thread(() -> question.complete("the Policy-Base's answer")).start()));
        assertEquals("the Policy-Base's answer", a.answer());
        assertEquals(t0, controller.sim().time(), "no simulated time passes while the robot waits for an answer");
    }
}
