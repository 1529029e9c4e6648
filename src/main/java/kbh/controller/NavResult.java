package kbh.controller;

import java.util.List;
import kbh.sim.RobotState;
import kbh.world.Point2;

/**
 * The report of one navigation leg of the Controller, for the Executive Supervisor.
 *
 * @param startTime         simulated seconds when the leg began
 * @param endTime           simulated seconds when it ended
 * @param pathLength        metres actually driven
 * @param closestApproach   smallest gap between the robot's body and a wall or person during the leg, metres
 * @param localizationError distance from the final pose to the goal, metres ("localizes itself")
 * @param trajectory        the driven path, sampled every 0.25 s
 */
public record NavResult(NavOutcome outcome, double startTime, double endTime, double pathLength,
                        double closestApproach, RobotState finalPose, double localizationError,
                        String reason, List<Point2> trajectory) {
    public NavResult {
        trajectory = List.copyOf(trajectory);
    }

    public double duration() {
        return endTime - startTime;
    }

    public boolean arrived() {
        return outcome == NavOutcome.ARRIVED;
    }
}
