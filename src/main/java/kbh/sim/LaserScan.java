package kbh.sim;

/**
 * An immutable laser scan (Player's laser proxy, Stage's sicklaser: 180 beams over 180 degrees,
 * 8 m), taken from the robot pose (x, y, yaw) at simulated time {@code time}; beam i points at
 * {@code yaw + angleMin + i * angleStep}; a beam that hits nothing reads {@code maxRange}.
 */
public final class LaserScan {
    private final double time;
    private final double x;
    private final double y;
    private final double yaw;
    private final double angleMin;
    private final double angleStep;
    private final double maxRange;
    private final double[] ranges;

    public LaserScan(double time, double x, double y, double yaw, double angleMin, double angleStep,
                     double maxRange, double[] ranges) {
        this.time = time;
        this.x = x;
        this.y = y;
        this.yaw = yaw;
        this.angleMin = angleMin;
        this.angleStep = angleStep;
        this.maxRange = maxRange;
        this.ranges = ranges.clone();
    }

    public double time() {
        return time;
    }

    public double x() {
        return x;
    }

    public double y() {
        return y;
    }

    public double yaw() {
        return yaw;
    }

    public double maxRange() {
        return maxRange;
    }

    public int count() {
        return ranges.length;
    }

    public double range(int i) {
        return ranges[i];
    }

    /** @return beam i's angle relative to the robot's heading, radians */
    public double relativeAngle(int i) {
        return angleMin + i * angleStep;
    }

    /** @return a copy of the ranges */
    public double[] ranges() {
        return ranges.clone();
    }

    /** @return the nearest reading */
    public double minRange() {
        double m = maxRange;
        for (double r : ranges) {
            m = Math.min(m, r);
        }
        return m;
    }
}
