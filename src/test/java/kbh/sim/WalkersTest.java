package kbh.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Walkers out of JBox2D's broadphase: a body only near a robot, and yet seen by the laser, blocking the robot and
 * walking exactly as when every walker was a body.
 */
class WalkersTest {
    @TempDir
    Path dir;

    private WorldModel world(String body) throws IOException {
        return TestWorlds.load(dir, body);
    }

    /** A corridor 4 m wide with people crossing and walking along it, the robot at its west end. */
    private static final String CORRIDOR = """
            position ( pose [ 0 0 0 0 ] )
            model ( pose [ 6 2.1 0 0 ] size [ 16 0.2 0.5 ] )
            model ( pose [ 6 -2.1 0 0 ] size [ 16 0.2 0.5 ] )
            person ( name "a" speed 0.6 route [ 3 1.5  3 -1.5 ] loop 1 start_time 0 )
            person ( name "b" speed 1.1 route [ 9 -0.3  1 -0.3 ] loop 1 start_time 1 )
            person ( name "c" speed 0.8 route [ 5 1.8  5 -1.8 ] loop 1 start_time 3 )
            person ( name "d" speed 0.4 route [ 12 0.4  2 0.4 ] loop 1 start_time 0 )
            person ( name "e" speed 1.2 route [ 7 -1.5  7 1.5 ] loop 1 start_time 5 )
            """;

    /** @return the robot at the origin, facing east, and the one person of the world file's line */
    private SimWorld robotAnd(String person) throws IOException {
        return new SimWorld(world("position ( pose [ 0 0 0 0 ] )\n" + person + "\n"));
    }

    /** @return the robot at the origin, facing east, after its first scan, a person standing at (x, y) */
    private SimWorld personStandingAt(double x, double y) throws IOException {
        SimWorld sim = robotAnd(String.format(Locale.ROOT,
                "person ( name \"p\" speed 0.5 route [ %s %s  3 -2 ] loop 0 start_time 1000 )", x, y));
        sim.step();
        sim.step();
        assertFalse(sim.floor().walkers().get(0).embodied(), "too far from the robot to be a JBox2D body");
        return sim;
    }

    @Test
    void theLaserSeesAWalkerWithoutABodyAtItsDistance() throws IOException {
        SimWorld sim = personStandingAt(3, 0.5);
        Walker p = sim.floor().walkers().get(0);
        LaserScan scan = sim.laserScan();
        int hits = 0;
        for (int i = 0; i < scan.count(); i++) {
            // Ray from the origin along (cos a, sin a) against the circle at (3, 0.5), radius 0.25.
            double a = scan.relativeAngle(i);
            double along = 3 * Math.cos(a) + 0.5 * Math.sin(a);
            double across2 = 3 * 3 + 0.5 * 0.5 - along * along;
            double r = p.radius();
            if (across2 < r * r - 1e-4) {
                assertEquals(along - Math.sqrt(r * r - across2), scan.range(i), 1e-4, "beam " + i);
                hits++;
            } else if (across2 > r * r + 1e-4) {
                assertEquals(SimWorld.LASER_RANGE, scan.range(i), 1e-9, "beam " + i);
            }
        }
        assertTrue(hits >= 5, "beams on the walker: " + hits);
    }

    @Test
    void theGapToAWalkerWithoutABodyIsMeasured() throws IOException {
        SimWorld sim = personStandingAt(1.3, 0.4); // a gap of 0.86 m
        Walker p = sim.floor().walkers().get(0);
        assertEquals(Math.hypot(1.3, 0.4) - p.radius() - SimWorld.ROBOT_RADIUS, sim.closestPerson(), 1e-5);
    }

    @Test
    void aWalkerInTheWayStopsTheRobotWhichFeelsIt() throws IOException {
        SimWorld sim = robotAnd("person ( name \"p\" speed 0.5 route [ 2 0  2 3 ] loop 0 start_time 1000 )");
        Walker p = sim.floor().walkers().get(0);
        sim.command(0.5, 0);
        boolean felt = false;
        for (int i = 0; i < 20 * 12; i++) {
            sim.step();
            felt |= sim.inContact();
            // JBox2D lets bodies sink into each other by a little over a centimetre before it pushes them apart.
            assertTrue(sim.robotState().x() < 2 - p.radius() - SimWorld.ROBOT_RADIUS + 0.02,
                    "drove into the walker: " + sim.robotState());
        }
        assertTrue(felt, "the robot's contact sensing never noticed the walker");
        assertTrue(p.embodied(), "touching the robot, the walker is a body");
        assertEquals(2, p.position().x, 1e-6, "the walker is not pushed");
        assertEquals(0, p.position().y, 1e-6);
        assertTrue(sim.robotState().x() > 2 - p.radius() - SimWorld.ROBOT_RADIUS - 0.02, "stopped against the walker, not short of it");
    }

    @Test
    void aWalkerWellAwayLosesItsBody() throws IOException {
        SimWorld sim = robotAnd("person ( name \"p\" speed 1 route [ 0 1  0 12 ] loop 0 start_time 0 )");
        Walker p = sim.floor().walkers().get(0);
        sim.step();
        assertTrue(p.embodied(), "starting 1 m from the robot");
        for (int i = 0; i < 20 * 11 && p.position().y < 11.5; i++) {
            sim.step();
        }
        assertFalse(p.embodied(), "gone from the broadphase at " + p.position());
    }

    @Test
    void walkersWalkBlockAndAreSeenTheSameWithOrWithoutBodies() throws IOException {
        WorldModel model = world(CORRIDOR);
        SimWorld near = new SimWorld(model, true, SimMethod.FEW_BODIES);
        SimWorld always = new SimWorld(model, true, SimMethod.ALL_BODIES);
        boolean touched = false;
        for (int i = 0; i < 20 * 60; i++) {
            // Straight east into the crowd, a little weave: it bumps into people on the way.
            double w = Math.sin(i / 40.0) * 0.4;
            near.command(0.5, w);
            always.command(0.5, w);
            near.step();
            always.step();
            touched |= near.inContact();
            assertEquals(always.robotState(), near.robotState(), "step " + i);
            assertEquals(always.inContact(), near.inContact(), "step " + i);
            assertEquals(always.people(), near.people(), "step " + i);
            assertArrayEquals(always.laserScan().ranges(), near.laserScan().ranges(), "step " + i);
            assertEquals(always.closestPerson(), near.closestPerson(), "step " + i);
        }
        assertTrue(touched, "the robot never touched anyone: the test proves less than it says");
    }

    @Test
    void theRobotNeverOverlapsAWalker() throws IOException {
        SimWorld sim = new SimWorld(world(CORRIDOR));
        for (int i = 0; i < 20 * 60; i++) {
            sim.command(0.5, Math.sin(i / 40.0) * 0.4);
            sim.step();
            RobotState r = sim.robotState();
            for (PersonState p : sim.people()) {
                double gap = Math.hypot(p.x() - r.x(), p.y() - r.y()) - p.radius() - SimWorld.ROBOT_RADIUS;
                assertTrue(gap > -0.02, p.name() + " overlaps the robot by " + -gap + " m at step " + i);
            }
        }
    }

    @Test
    void aFleetsRobotsSeeEachOther() throws IOException {
        List<SimWorld> fleet = SimFloor.fleet(world("""
                position ( name "r1" pose [ 0 0 0 0 ] )
                position ( name "r2" pose [ 4 0 0 180 ] )
                """));
        // Beam 90 points just left of straight ahead; the other robot is a circle 4 m away on the heading.
        double a = fleet.get(0).laserScan().relativeAngle(90);
        double along = 4 * Math.cos(a);
        double across = 4 * Math.sin(a);
        double expected = along - Math.sqrt(SimWorld.ROBOT_RADIUS * SimWorld.ROBOT_RADIUS - across * across);
        assertEquals(expected, fleet.get(0).laserScan().range(90), 1e-4);
        assertEquals(expected, fleet.get(1).laserScan().range(90), 1e-4);
    }
}
