package kbh.controller;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import kbh.sim.SimWorld;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;

/** The robot reaches every named place of both bundled worlds, on a tour from its start. */
class WorldSweepTest {
    static Path worlds() {
        return Path.of(System.getProperty("kbh.home", ".")).resolve("worlds");
    }

    private static void tour(String file) {
        WorldModel world = WorldModel.load(worlds().resolve(file));
        Controller c = new Controller(new SimWorld(world));
        for (Place p : world.places()) {
            NavResult r = c.goTo(p);
            assertEquals(NavOutcome.ARRIVED, r.outcome(), p.name() + ": " + r.reason());
            assertTrue(r.localizationError() < 0.15, p.name() + " error " + r.localizationError());
            assertTrue(r.closestApproach() > 0.02, p.name() + " scraped a wall: " + r.closestApproach());
        }
    }

    @Test
    void hospitalTourReachesEveryPlace() {
        tour("hospital.world");
    }

    @Test
    void officeTourReachesEveryPlace() {
        tour("office.world");
    }
}
