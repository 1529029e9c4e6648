package kbh.util;

/** Angles for people: the simulator's yaw in radians grows without bound as the robot turns. */
public final class Angles {
    private Angles() {
    }

    /** @return a yaw in radians as degrees in (-180, 180] */
    public static double degrees(double yaw) {
        double d = Math.toDegrees(Math.IEEEremainder(yaw, 2 * Math.PI));
        return d <= -180 ? d + 360 : d;
    }
}
