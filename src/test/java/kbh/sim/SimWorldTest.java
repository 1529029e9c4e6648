package kbh.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The JBox2D stand-in for Player/Stage: kinematics, limits, laser, people, clock and brake. */
class SimWorldTest {
    @TempDir
    Path dir;

    private WorldModel world(String body) throws IOException {
        return TestWorlds.load(dir, body);
    }

    private static void run(SimWorld sim, double seconds) {
        long n = Math.round(seconds / SimWorld.DT);
        for (long i = 0; i < n; i++) {
            sim.step();
        }
    }

    @Test
    void clockCountsExactSteps() throws IOException {
        SimWorld sim = new SimWorld(world("position ( pose [ 0 0 0 0 ] )\n"));
        run(sim, 100);
        assertEquals(2000, sim.steps());
        assertEquals(100.0, sim.time());
        assertEquals(100.0, sim.robotState().time());
    }

    @Test
    void driveRespectsSpeedAndAccelerationLimits() throws IOException {
        SimWorld sim = new SimWorld(world("position ( pose [ 0 0 0 0 ] )\n"));
        sim.command(2.0, 0); // asks for more than the pioneer can do
        sim.step();
        assertEquals(SimWorld.MAX_ACCEL * SimWorld.DT, sim.robotState().v(), 1e-6);
        run(sim, 5);
        assertEquals(SimWorld.MAX_SPEED, sim.robotState().v(), 1e-6);
        // 1 s ramp (0.25 m) then 4.05 s at full speed
        assertEquals(0.5 * 0.5 * 1.0 + 0.5 * (5.05 - 1.0), sim.robotState().x(), 0.03);
        assertEquals(0, sim.robotState().y(), 1e-6);
    }

    @Test
    void turningOnTheSpotFollowsTheUnicycleModel() throws IOException {
        SimWorld sim = new SimWorld(world("position ( pose [ 1 2 0 0 ] )\n"));
        sim.command(0, Math.toRadians(180));
        run(sim, 2);
        RobotState s = sim.robotState();
        assertEquals(1, s.x(), 1e-5);
        assertEquals(2, s.y(), 1e-5);
        // 20 steps ramping up by 4.5 deg/s each, then 20 steps at 90 deg/s
        double expected = 0;
        for (int k = 1; k <= 40; k++) {
            expected += Math.min(k * SimWorld.MAX_TURN_ACCEL * SimWorld.DT, SimWorld.MAX_TURN_RATE) * SimWorld.DT;
        }
        assertEquals(expected, s.yaw(), 1e-5);
        // Driving an arc: v = 0.5, w = 0.5 rad/s; after the ramps the robot is on a circle of radius 1.
        SimWorld arc = new SimWorld(world("position ( pose [ 0 0 0 0 ] )\n"));
        arc.command(0.5, 0.5);
        run(arc, 30);
        RobotState a = arc.robotState();
        assertEquals(0.5, a.v(), 1e-4);
        assertEquals(0.5, a.w(), 1e-4);
    }

    @Test
    void wallsStopTheRobotAndAreSeenByTheLaser() throws IOException {
        SimWorld sim = new SimWorld(world("position ( pose [ 0 0 0 0 ] )\nmodel ( pose [ 3 0 0 0 ] size [ 0.2 4 0.5 ] )\n"));
        LaserScan scan = sim.laserScan();
        assertEquals(180, scan.count());
        double ahead = scan.range(90);
        assertEquals(2.9, ahead, 0.02); // wall face at x = 2.9
        assertEquals(8.0, scan.range(0), 1e-6); // straight right: nothing within 8 m
        sim.command(0.5, 0);
        run(sim, 15);
        assertTrue(sim.robotState().x() < 2.9 - SimWorld.ROBOT_RADIUS + 0.02, "went through the wall: " + sim.robotState());
        assertTrue(sim.inContact());
        assertTrue(sim.closestWall() < 0.02, "closest " + sim.closestWall());
    }

    @Test
    void peopleWalkTheirRouteAndAreSeenByTheLaser() throws IOException {
        SimWorld sim = new SimWorld(world("""
                position ( pose [ 0 0 0 0 ] )
                person ( name "visitor" speed 0.5 route [ 3 2  3 -2 ] loop 0 start_time 2 )
                """));
        run(sim, 2);
        assertEquals(2, sim.people().get(0).y(), 1e-6); // waits for start_time
        run(sim, 4);
        PersonState p = sim.people().get(0);
        assertEquals("visitor", p.name());
        assertEquals(0, p.y(), 0.03);
        assertEquals(3 - p.radius(), sim.laserScan().range(90), 0.05);
        run(sim, 10);
        assertEquals(-2, sim.people().get(0).y(), 1e-4); // stops at the end of a route without loop
    }

    @Test
    void emergencyStopHaltsWithinOneStep() throws IOException {
        SimWorld sim = new SimWorld(world("position ( pose [ 0 0 0 0 ] )\n"));
        sim.command(0.5, 0.3);
        run(sim, 3);
        assertTrue(sim.robotState().v() > 0.4);
        sim.setEmergencyStop(true); // as from the emergency brake thread
        sim.step();
        RobotState braked = sim.robotState();
        assertEquals(0, braked.v(), 1e-9);
        assertEquals(0, braked.w(), 1e-9);
        run(sim, 2);
        assertEquals(braked.x(), sim.robotState().x());
        assertEquals(braked.yaw(), sim.robotState().yaw());
        sim.setEmergencyStop(false);
        run(sim, 1);
        assertTrue(sim.robotState().v() > 0.1, "drives again after release");
    }
}
