package kbh.controller;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import kbh.sim.SimWorld;
import kbh.world.StageWorldsTestAccess;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Navigation on Stage's own floor plans, between points a person would call reachable. */
class StageMapNavigationTest {
    @Test
    void acrossTheCave() {
        WorldModel m = WorldModel.load(StageWorldsTestAccess.stage().resolve("simple.world"));
        Controller c = new Controller(new SimWorld(m));
        // from r0's start in the south-west corner, round the rocks, to the open north-east
        NavResult r = c.goTo(5.4, 4.8);
        assertEquals(NavOutcome.ARRIVED, r.outcome(), r.reason());
    }

    @Test
    void alongStagesHospitalCorridor(@TempDir Path dir) throws IOException {
        WorldModel m = WorldModel.load(StageWorldsTestAccess.hospitalSectionWorld(dir));
        Controller c = new Controller(new SimWorld(m));
        NavResult r = c.goTo(m.findPlace("eastHall").orElseThrow());
        assertEquals(NavOutcome.ARRIVED, r.outcome(), r.reason());
    }
}
