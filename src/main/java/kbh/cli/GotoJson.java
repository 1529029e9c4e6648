package kbh.cli;

import kbh.controller.NavOutcome;
import kbh.controller.NavResult;
import kbh.sim.RobotState;
import kbh.sim.SimWorld;
import kbh.util.Decimals;
import kbh.util.JsonPose;

/**
 * What {@code kbh goto --json} prints: one object, in this order, times in seconds to 0.01, distances in
 * metres to 0.001; a distance never measured (no person seen) is {@code null}.
 */
record GotoJson(NavOutcome outcome, String from, String to, @Decimals(2) double startTime,
        @Decimals(2) double endTime, @Decimals(2) double duration, String clock, @Decimals(3) double pathLength,
        @Decimals(3) double closestApproach, @Decimals(3) double closestWall, @Decimals(3) double closestPerson,
        JsonPose finalPose, @Decimals(4) double localizationError, String reason) {

    /** @return the report of one leg driven in a simulated world */
    static GotoJson of(String from, String to, NavResult r, SimWorld sim) {
        RobotState f = r.finalPose();
        return new GotoJson(r.outcome(), from, to, r.startTime(), r.endTime(), r.duration(),
                GotoCommand.clock(r.duration()), r.pathLength(), r.closestApproach(), sim.closestWall(),
                sim.closestPerson(), JsonPose.of(f.x(), f.y(), f.yaw()), r.localizationError(), r.reason());
    }
}
