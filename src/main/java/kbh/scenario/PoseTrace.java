package kbh.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import kbh.controller.StepObserver;
import kbh.sim.SimWorld;
import kbh.util.Decimals;
import com.fasterxml.jackson.annotation.JsonProperty;

/** Samples the robot's pose at a fixed interval of simulated time, for {@code --json}'s trace. */
public final class PoseTrace implements StepObserver {
    /** One simulated second, the default of {@code --trace-every}. */
    public static final long DEFAULT_MILLIS = 1000;
    /** The longest interval: an hour (a pose an hour is already hardly a trace). */
    static final double MAX_SECONDS = 3600;

    /**
     * A pose at a simulated time; as JSON {@code {"t":1.0,"x":-10.0,"y":0.0,"yaw_deg":180.0}}.
     *
     * @param t simulated seconds
     */
    public record Pose(double t, @Decimals(4) double x, @Decimals(4) double y,
            @JsonProperty("yaw_deg") @Decimals(1) double yawDeg) {
    }

    private final long every;
    private final List<Pose> poses = new ArrayList<>();
    private long steps;

    /** @param everyMillis simulated time between two poses, at least one physics step */
    PoseTrace(long everyMillis) {
        this.every = Math.max(1, Math.round(everyMillis / 1000.0 / SimWorld.DT));
    }

    /**
     * @param text seconds as a person typed them (--trace-every)
     * @return the interval in milliseconds, a whole number of physics steps
     * @throws IllegalArgumentException in one line naming the option and what is wrong
     */
    public static long checkedMillis(String text) {
        double s;
        try {
            s = Double.parseDouble(text.trim());
        } catch (NumberFormatException e) {
            s = Double.NaN;
        }
        if (!Double.isFinite(s) || s < SimWorld.DT || s > MAX_SECONDS) {
            throw new IllegalArgumentException(String.format(Locale.ROOT, "--trace-every takes seconds of simulated"
                    + " time from %s (one physics step) to %.0f, not '%s'", Double.toString(SimWorld.DT), MAX_SECONDS,
                    kbh.util.Printable.inLine(text)));
        }
        return Math.round(Math.round(s / SimWorld.DT) * SimWorld.DT * 1000);
    }

    @Override
    public void afterStep(SimWorld sim) {
        if (++steps % every == 0) {
            var r = sim.robotState();
            synchronized (poses) {
                poses.add(new Pose(Math.round(r.time() * 1000) / 1000.0, r.x(), r.y(), kbh.util.Angles.degrees(r.yaw())));
            }
        }
    }

    List<Pose> poses() {
        synchronized (poses) {
            return List.copyOf(poses);
        }
    }
}
