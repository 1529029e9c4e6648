package kbh.controller;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import kbh.sim.SimWorld;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;

/**
 * The robot and the bundled hospital's visitor never wait for each other for ever (issue 15,
 * defect 4): the visitor's loop takes the Reception Room doorway, the one the robot needs from
 * the Intensive Care Unit. The robot starts its leg at every phase of the visitor's 59 s loop.
 */
class VisitorStandoffTest {
    /** The leg takes about 65 s when nobody is in the way; a standoff may add a give-way or two. */
    private static final double LEG_BOUND = 150;
    /** One lap of the visitor's route in hospital.world (35.4 m at 0.6 m/s), rounded up. */
    private static final int LAP = 59;

    private static NavResult legAfter(WorldModel world, int wait) {
        Place icu = world.findPlace("intensiveCareUnit").orElseThrow();
        Controller c = new Controller(new SimWorld(world.withRobotStart(icu.x(), icu.y(), Math.toRadians(-90))));
        // The visitor starts at 30 s; standing in the ICU the robot is nowhere near them.
        c.idle(30 + wait);
        return c.goTo(world.findPlace("receptionRoom").orElseThrow());
    }

    @Test
    void theLegToTheReceptionArrivesWithinABoundAtEveryPhaseOfTheVisitorsLoop() {
        WorldModel world = WorldModel.load(WorldSweepTest.worlds().resolve("hospital.world"));
        List<String> late = new ArrayList<>();
        int gaveWay = 0;
        for (int wait = 0; wait < LAP; wait++) {
            NavResult r = legAfter(world, wait);
            double took = r.duration();
            if (r.outcome() != NavOutcome.ARRIVED || took > LEG_BOUND) {
                late.add(String.format("wait %d s: %s after %.1f s (%s)", wait, r.outcome(), took, r.reason()));
            }
            if (r.reason().contains("gave way")) {
                gaveWay++;
            }
        }
        assertEquals(List.of(), late, "legs that did not arrive within " + LEG_BOUND + " s");
        // The sweep does meet the visitor in the doorway: without a standoff it would prove nothing.
        assertTrue(gaveWay > 0, "the robot never had to give way; the sweep missed the standoff");
    }
}
