package kbh.sim;

/**
 * How the floor finds what touches and what the laser sees; the runs are the same to the bit either way (every
 * walker walks, blocks and is seen alike), only the cost differs.
 */
public enum SimMethod {
    /**
     * A walker is a JBox2D body only while a robot is near enough to touch it soon, and each scan asks only the
     * shapes its beams point at ({@link Laser}).
     */
    FEW_BODIES,
    /**
     * The method before issue 28, kept for {@code kbh bench sim} to compare in the same run: every walker a kinematic
     * body in JBox2D's broadphase from the start, every beam a {@code World.raycast} ({@link WorldRaycastLaser}).
     * The gaps to walkers are measured from the walkers' own circles by both methods.
     */
    ALL_BODIES
}
