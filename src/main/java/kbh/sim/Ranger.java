package kbh.sim;

import java.util.List;
import org.jbox2d.common.Vec2;
import org.jbox2d.dynamics.World;

/** A robot's 180-beam laser (Stage's sicklaser), as the floor's {@link SimMethod} computes it. */
interface Ranger {
    /**
     * @param from the laser's origin, the robot's centre
     * @param walkers every walker, bodied or not
     * @return the range of each beam, metres ({@link SimWorld#LASER_RANGE} where it meets nothing), beam i at
     *     {@code yaw - FOV/2 + i * FOV/(beams-1)}
     */
    double[] scan(World world, Vec2 from, double yaw, List<Walker> walkers);
}
