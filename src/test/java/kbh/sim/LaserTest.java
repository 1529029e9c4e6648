package kbh.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The laser asks only the shapes a beam points at, and reads what JBox2D's World.raycast reads, beam for beam. */
class LaserTest {
    @TempDir
    Path dir;

    @Test
    void everyBeamReadsWhatWorldRaycastReads() throws IOException, InterruptedException {
        // Walls square and turned, a room behind a wall, people all round, a second robot: every kind of target.
        WorldModel model = TestWorlds.load(dir, """
                position ( name "r1" pose [ 0 0 0 0 ] )
                position ( name "r2" pose [ 3 -1.5 0 90 ] )
                model ( pose [ 5 3 0 0 ] size [ 14 0.2 0.5 ] )
                model ( pose [ 5 -3 0 0 ] size [ 14 0.2 0.5 ] )
                model ( pose [ 7 0 0 30 ] size [ 0.3 2 0.5 ] )
                model ( pose [ -2 0 0 -60 ] size [ 0.2 3 0.5 ] )
                model ( pose [ 9 5 0 0 ] size [ 2 2 0.5 ] )
                person ( name "a" speed 0.6 route [ 2 2  2 -2 ] loop 1 start_time 0 )
                person ( name "b" speed 1.1 route [ 10 -0.5  -1 -0.5 ] loop 1 start_time 1 )
                person ( name "c" speed 0.8 route [ 4 2.5  4 -2.5 ] loop 1 start_time 3 )
                person ( name "d" speed 0.4 route [ 11 1  -1 1 ] loop 1 start_time 0 )
                person ( name "e" speed 1.2 route [ 6 -2.5  6 2.5 ] loop 1 start_time 5 )
                """);
        List<SimWorld> aimed = fleet(model, SimMethod.FEW_BODIES);
        List<SimWorld> everyRay = fleet(model, SimMethod.ALL_BODIES);
        for (int i = 0; i < 20 * 40; i++) {
            for (List<SimWorld> f : List.of(aimed, everyRay)) {
                f.get(0).command(0.4, Math.sin(i / 30.0));
                f.get(1).command(0.3, Math.cos(i / 25.0));
                step(f);
            }
            for (int r = 0; r < 2; r++) {
                assertEquals(everyRay.get(r).robotState(), aimed.get(r).robotState(), "robot " + r + ", step " + i);
                assertArrayEquals(everyRay.get(r).laserScan().ranges(), aimed.get(r).laserScan().ranges(),
                        "robot " + r + ", step " + i);
            }
        }
    }

    private static List<SimWorld> fleet(WorldModel model, SimMethod method) {
        SimFloor floor = new SimFloor(model, true, model.robots(), method);
        return List.of(new SimWorld(floor, 0), new SimWorld(floor, 1));
    }

    /** One step of both robots, each on a thread of its own as in a fleet. */
    private static void step(List<SimWorld> fleet) throws InterruptedException {
        Thread second = new Thread(fleet.get(1)::step);
        second.start();
        fleet.get(0).step();
        second.join();
    }
}
