package kbh.scenario;

import java.util.List;
import java.util.Map;
import kbh.sim.RobotState;
import kbh.util.Timeline;
import kbh.world.Point2;
import kbh.world.WorldModel;

/**
 * What a scenario run produced: its timeline, the final report lines, the
 * robot's path, and where it ended.
 *
 * @param title one line naming the scenario, world and Policy-Base
 * @param events the timeline
 * @param report one line per request or object: what became of it
 * @param trajectory the robot's positions, every half second of simulated time
 * @param world the world it ran in
 * @param finalPose the robot's last pose
 * @param completed true when everything ended before the time limit
 * @param refused true when the request was refused before the robot moved, or the run stopped on a fault
 * @param poses the robot's pose at the run's trace interval ({@code --trace-every}), for {@code --json}
 * @param robotPaths each robot of a fleet by name, in the world's order, with its positions every half second (the
 *     report says where each stands; finalPose is the first's); empty for one robot, whose path is trajectory
 */
public record ScenarioResult(String title, List<Timeline.Event> events, List<String> report, List<Point2> trajectory,
        WorldModel world, RobotState finalPose, boolean completed, boolean refused, List<PoseTrace.Pose> poses,
        Map<String, List<Point2>> robotPaths) {
    /** @return the names of a fleet's robots, in the world's order (empty for one robot) */
    public List<String> robots() {
        return List.copyOf(robotPaths.keySet());
    }

    /** A lone robot's result. */
    public ScenarioResult(String title, List<Timeline.Event> events, List<String> report, List<Point2> trajectory,
            WorldModel world, RobotState finalPose, boolean completed, boolean refused, List<PoseTrace.Pose> poses) {
        this(title, events, report, trajectory, world, finalPose, completed, refused, poses, Map.of());
    }

    /** A result without a pose trace. */
    public ScenarioResult(String title, List<Timeline.Event> events, List<String> report, List<Point2> trajectory,
            WorldModel world, RobotState finalPose, boolean completed, boolean refused) {
        this(title, events, report, trajectory, world, finalPose, completed, refused, List.of());
    }
}
