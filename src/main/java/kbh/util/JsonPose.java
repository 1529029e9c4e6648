package kbh.util;

import com.fasterxml.jackson.annotation.JsonProperty;

/**
 * A robot pose as KBH's JSON prints it: metres to 0.1 mm, the heading in degrees to 0.1.
 *
 * @param x metres east
 * @param y metres north
 * @param yawDeg the heading in degrees, in (-180, 180]
 */
public record JsonPose(@Decimals(4) double x, @Decimals(4) double y,
        @JsonProperty("yaw_deg") @Decimals(1) double yawDeg) {

    /** @return the pose of a yaw in radians, as the simulator keeps it */
    public static JsonPose of(double x, double y, double yawRadians) {
        return new JsonPose(x, y, Angles.degrees(yawRadians));
    }
}
