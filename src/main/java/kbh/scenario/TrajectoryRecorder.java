package kbh.scenario;

import java.util.ArrayList;
import java.util.List;
import kbh.controller.StepObserver;
import kbh.sim.SimWorld;
import kbh.world.Point2;

/** Samples the robot's position every half second of simulated time. */
final class TrajectoryRecorder implements StepObserver {
    private final List<Point2> points = new ArrayList<>();
    private long steps;

    @Override
    public void afterStep(SimWorld sim) {
        if (steps++ % Math.round(0.5 / SimWorld.DT) == 0) {
            var s = sim.robotState();
            synchronized (points) {
                points.add(new Point2(s.x(), s.y()));
            }
        }
    }

    List<Point2> points() {
        synchronized (points) {
            return List.copyOf(points);
        }
    }
}
