package kbh.scenario;

import java.io.IOException;
import java.nio.file.Path;
import com.fasterxml.jackson.annotation.JsonProperty;
import java.util.List;
import java.util.Set;
import kbh.util.JsonOutput;
import kbh.util.JsonPose;
import kbh.util.Timeline;
import kbh.world.Point2;
import kbh.world.WorldRenderer;

/** Writes a scenario's result for people (the form of Table 5.3.4-1), as JSON lines, or as a map. */
public final class ScenarioText {
    /** Events marked on the map: where services start and end. */
    private static final Set<kbh.util.EventKind> MARKED = Set.of(kbh.util.EventKind.SERVICE_STARTED,
            kbh.util.EventKind.SERVICE_COMPLETED, kbh.util.EventKind.SERVICE_FAILED, kbh.util.EventKind.BACK_AT_START,
            kbh.util.EventKind.BRAKED, kbh.util.EventKind.DELIVERED, kbh.util.EventKind.NOT_DELIVERED);

    /**
     * The last JSON line of a run: the final report, whether the run finished, where the robot stands, and its
     * pose at every trace interval (--trace-every) until then.
     */
    private record Outcome(List<String> report, boolean completed, @JsonProperty("final_pose") JsonPose finalPose,
            List<PoseTrace.Pose> trace) {
    }

    private ScenarioText() {
    }

    /** @return the timeline as a two-column table, then the final report */
    public static String table(ScenarioResult r) {
        StringBuilder b = new StringBuilder();
        b.append("KBH ").append(r.title()).append('\n').append('\n');
        b.append(String.format("%-10s  %s%n", "Clock", "Event (simulated time hh:mm:ss)"));
        b.append(String.format("%-10s  %s%n", "--------", "-----"));
        for (Timeline.Event e : r.events()) {
            b.append(String.format("%-10s  %s%n", e.clock(), e.text()));
        }
        b.append('\n').append("Final report:").append('\n');
        for (String line : r.report()) {
            b.append("  ").append(line).append('\n');
        }
        String where = r.robots().isEmpty() ? String.format("robot at (%.2f, %.2f)", r.finalPose().x(),
                r.finalPose().y()) : r.robots().size() + " robots (each above)";
        b.append(String.format("  %s, simulated time %s%s%n", where,
                Timeline.clock(Math.round(r.finalPose().time() * 1000)),
                r.completed() ? "" : r.refused() ? " -- the run stopped on a fault (see above)"
                        : " -- the scenario did NOT finish before its time limit"));
        return b.toString();
    }

    /** @return every event as one JSON line, then one line with the report */
    public static String jsonLines(ScenarioResult r) {
        StringBuilder b = new StringBuilder();
        for (Timeline.Event e : r.events()) {
            b.append(JsonOutput.line(e)).append('\n');
        }
        JsonPose pose = JsonPose.of(r.finalPose().x(), r.finalPose().y(), r.finalPose().yaw());
        b.append(JsonOutput.line(new Outcome(r.report(), r.completed(), pose, r.poses()))).append(System.lineSeparator());
        return b.toString();
    }

    /**
     * Draws the world, the robot's path and where services started and ended.
     *
     * @return the legend of the numbered markers, one line each ("1 00:00:40 Execution of ...")
     */
    public static java.util.List<String> drawPng(ScenarioResult r, Path png) throws IOException {
        java.util.List<String> legend = new java.util.ArrayList<>();
        WorldRenderer w = new WorldRenderer(r.world());
        if (r.robotPaths().isEmpty()) {
            w = w.withTrajectory(r.trajectory());
        }
        int k = 0;
        for (var path : r.robotPaths().entrySet()) {
            w = w.withTrajectory(path.getValue(), FLEET_COLORS.get(k++ % FLEET_COLORS.size()));
        }
        int n = 0;
        for (Timeline.Event e : r.events()) {
            if (MARKED.contains(e.kind())) {
                Point2 at = positionAt(r, e);
                if (at != null) {
                    w = w.withMarker(at, (++n) + " " + e.clock());
                    legend.add(n + " " + e.clock() + " " + e.text());
                }
            }
        }
        w.withTitle(r.title()).withEvents(legend).write(png);
        return legend;
    }

    /** A fleet's robots' paths, in the world's order: green (as one robot's), blue, purple, brown. */
    private static final java.util.List<java.awt.Color> FLEET_COLORS = java.util.List.of(new java.awt.Color(0, 150, 60),
            new java.awt.Color(30, 90, 220), new java.awt.Color(150, 40, 170), new java.awt.Color(140, 90, 30));

    /** @return where the robot the event is about stood at its time (a fleet's event names its robot first) */
    private static Point2 positionAt(ScenarioResult r, Timeline.Event e) {
        java.util.List<Point2> path = r.trajectory();
        int colon = e.text().indexOf(": ");
        if (!r.robotPaths().isEmpty()) {
            path = colon < 0 ? null : r.robotPaths().get(e.text().substring(0, colon));
        }
        if (path == null) {
            return null;
        }
        int i = (int) Math.min(path.size() - 1, e.simMillis() / 500);
        return i < 0 ? null : path.get(i);
    }
}
