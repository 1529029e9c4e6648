package kbh.controller;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import kbh.sim.PersonState;
import kbh.sim.RobotState;
import kbh.sim.SimWorld;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The Controller layer: obstacle stop, unreachable goals, determinism, brake and abort. */
class ControllerTest {
    @TempDir
    Path dir;

    private static final String ROOM = """
            position ( name "r" pose [ 0 0 0 0 ] )
            model ( pose [ 6.5 4 0 0 ] size [ 15 0.2 0.5 ] )
            model ( pose [ 6.5 -4 0 0 ] size [ 15 0.2 0.5 ] )
            model ( pose [ -1 0 0 0 ] size [ 0.2 8 0.5 ] )
            model ( pose [ 14 0 0 0 ] size [ 0.2 8 0.5 ] )
            place ( name "goal" pose [ 12 0 0 0 ] )
            """;

    private Controller controller(String text) throws IOException {
        Path w = dir.resolve("t.world");
        Files.writeString(w, text);
        return new Controller(new SimWorld(WorldModel.load(w)));
    }

    @Test
    void stopsForAPersonCrossingAndGoesOnWhenClear() throws IOException {
        Controller c = controller(ROOM + "person ( name \"crossing\" speed 0.5 route [ 6 3.5  6 -3.5 ] loop 0 start_time 4 )\n");
        AtomicBoolean haltedNearPerson = new AtomicBoolean();
        c.addStepObserver(sim -> {
            RobotState r = sim.robotState();
            PersonState p = sim.people().get(0);
            double d = Math.hypot(p.x() - r.x(), p.y() - r.y());
            if (Math.abs(r.v()) < 0.01 && d < 1.5 && r.x() < p.x() && r.x() > 1) {
                haltedNearPerson.set(true);
            }
        });
        NavResult r = c.goTo(c.sim().model().findPlace("goal").orElseThrow());
        assertEquals(NavOutcome.ARRIVED, r.outcome(), r.reason());
        assertTrue(haltedNearPerson.get(), "the robot never halted for the person");
        assertTrue(c.sim().closestPerson() > 0.3, "came too close: " + c.sim().closestPerson());
    }

    @Test
    void theRouteShownIsTheLegStillAheadEndingAtTheGoal() throws IOException {
        // An obstacle in the middle makes the leg bend, so its route has waypoints to pass.
        Controller c = controller(ROOM + "model ( pose [ 6 0 0 0 ] size [ 1 4 0.5 ] )\n");
        java.util.List<Integer> sizes = new java.util.ArrayList<>();
        java.util.List<String> wrong = new java.util.ArrayList<>();
        c.addStepObserver(sim -> {
            java.util.List<kbh.world.Point2> route = c.route();
            sizes.add(route.size());
            if (!route.isEmpty()) {
                kbh.world.Point2 end = route.get(route.size() - 1);
                if (Math.hypot(end.x() - 12, end.y()) > 1e-9) {
                    wrong.add("the route ends at " + end + ", not at the goal");
                }
            }
        });
        NavResult r = c.goTo(c.sim().model().findPlace("goal").orElseThrow());
        assertEquals(NavOutcome.ARRIVED, r.outcome(), r.reason());
        assertTrue(wrong.isEmpty(), wrong.toString());
        assertTrue(sizes.get(0) > 1, "no bend in the route: " + sizes.get(0));
        assertEquals(1, (int) sizes.get(sizes.size() - 1), "passed waypoints stay on the route shown");
        for (int i = 1; i < sizes.size(); i++) {
            assertTrue(sizes.get(i) <= sizes.get(i - 1), "the route grew without a re-plan at step " + i);
        }
        assertTrue(c.route().isEmpty(), "a route is shown after the leg ended");
    }

    @Test
    void goalInsideAClosedBoxIsUnreachableWithoutDriving() throws IOException {
        Controller c = controller(ROOM + """
                model ( pose [ 8 2 0 0 ] size [ 3 0.1 0.5 ] )
                model ( pose [ 8 -1 0 0 ] size [ 3 0.1 0.5 ] )
                model ( pose [ 6.5 0.5 0 0 ] size [ 0.1 3 0.5 ] )
                model ( pose [ 9.5 0.5 0 0 ] size [ 0.1 3 0.5 ] )
                place ( name "vault" pose [ 8 0.5 0 0 ] )
                """);
        NavResult r = c.goTo(c.sim().model().findPlace("vault").orElseThrow());
        assertEquals(NavOutcome.UNREACHABLE, r.outcome());
        assertEquals(0, c.sim().steps());
        assertEquals(r.startTime(), r.endTime());
        assertEquals(0, r.pathLength());
    }

    private static long[] tourBits(Path world) {
        WorldModel m = WorldModel.load(world);
        Controller c = new Controller(new SimWorld(m));
        for (String p : new String[] {"femaleWard", "doctorsRoom", "westCorridorLeft"}) {
            assertEquals(NavOutcome.ARRIVED, c.goTo(m.findPlace(p).orElseThrow()).outcome());
        }
        RobotState f = c.sim().robotState();
        return new long[] {Double.doubleToLongBits(f.x()), Double.doubleToLongBits(f.y()),
            Double.doubleToLongBits(f.yaw()), Double.doubleToLongBits(f.time())};
    }

    @Test
    void sameRunTwiceGivesTheSameFinalPoseBitForBit() {
        Path hospital = WorldSweepTest.worlds().resolve("hospital.world");
        long[] a = tourBits(hospital);
        long[] b = tourBits(hospital);
        assertEquals(a[0], b[0]);
        assertEquals(a[1], b[1]);
        assertEquals(a[2], b[2]);
        assertEquals(a[3], b[3]);
    }

    @Test
    void emergencyStopHoldsTheRobotUntilReleaseWhileTimePasses() throws IOException {
        Controller c = controller(ROOM);
        AtomicInteger violations = new AtomicInteger();
        double[] stoppedAt = new double[2];
        c.addStepObserver(sim -> {
            long n = sim.steps();
            if (n == 100) { // 5.0 s: the brake thread presses the button
                c.emergencyStop();
            } else if (n > 100 && n <= 300) {
                RobotState r = sim.robotState();
                if (n == 101) {
                    stoppedAt[0] = r.x();
                    stoppedAt[1] = r.y();
                }
                if (Math.abs(r.v()) > 1e-9 || r.x() != stoppedAt[0] || r.y() != stoppedAt[1]) {
                    violations.incrementAndGet();
                }
                if (n == 300) { // 15.0 s
                    c.release();
                }
            }
        });
        NavResult r = c.goTo(12, 0);
        assertEquals(NavOutcome.ARRIVED, r.outcome(), r.reason());
        assertEquals(0, violations.get(), "moved while braked");
        assertTrue(stoppedAt[0] > 1, "was driving when braked: " + stoppedAt[0]);
        assertTrue(r.endTime() > 10 + 12 / 0.5, "the brake time counts: " + r.endTime());
    }

    @Test
    void abortEndsTheLegAtTheNextStep() throws IOException {
        Controller c = controller(ROOM);
        c.addStepObserver(sim -> {
            if (sim.steps() == 60) {
                c.abort();
            }
        });
        NavResult r = c.goTo(12, 0);
        assertEquals(NavOutcome.ABORTED, r.outcome());
        assertEquals(3.0, r.endTime(), 1e-9);
    }

    @Test
    void followingASlowPersonDownANarrowCorridorIsNoStandoff() throws IOException {
        Controller c = controller("""
                position ( name "r" pose [ 0 0 0 0 ] )
                model ( pose [ 6 0.75 0 0 ] size [ 14 0.1 0.5 ] )
                model ( pose [ 6 -0.75 0 0 ] size [ 14 0.1 0.5 ] )
                model ( pose [ -1 0 0 0 ] size [ 0.1 1.5 0.5 ] )
                model ( pose [ 13 0 0 0 ] size [ 0.1 1.5 0.5 ] )
                person ( name "slow" speed 0.04 route [ 1.2 0  4.2 0 ] loop 0 start_time 0 )
                """);
        NavResult r = c.goTo(3, 0);
        assertEquals(NavOutcome.ARRIVED, r.outcome(), r.reason());
        // Slower than the robot's creep, the person holds it far longer than the give-way time, but it gets on.
        assertTrue(r.duration() > 4 * GiveWay.AFTER, "never caught up with the person: " + r.duration() + " s");
        assertTrue(!r.reason().contains("gave way"), r.reason());
    }

    @Test
    void aPersonWhoNeverMovesAsideBlocksTheRobotInANarrowCorridor() throws IOException {
        Controller c = controller("""
                position ( name "r" pose [ 0 0 0 0 ] )
                model ( pose [ 6 0.75 0 0 ] size [ 14 0.1 0.5 ] )
                model ( pose [ 6 -0.75 0 0 ] size [ 14 0.1 0.5 ] )
                model ( pose [ -1 0 0 0 ] size [ 0.1 1.5 0.5 ] )
                model ( pose [ 13 0 0 0 ] size [ 0.1 1.5 0.5 ] )
                person ( name "statue" route [ 6 0 ] )
                """);
        NavResult r = c.goTo(11, 0);
        assertEquals(NavOutcome.BLOCKED, r.outcome(), r.reason());
        assertTrue(r.reason().contains("obstacle"), r.reason());
        assertTrue(r.finalPose().x() < 6, "drove through the person");
        // The robot gave way (backed off: no room beside the way), then gave up within a bound, not the leg's 600 s.
        assertTrue(r.reason().contains("gave way 3 times"), r.reason());
        assertTrue(r.duration() < 200, "took " + r.duration() + " s: " + r.reason());
    }
}
