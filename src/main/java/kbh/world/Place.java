package kbh.world;

/**
 * A named location of the service environment (the thesis's location facts, e.g.
 * {@code femaleWard} = 109): where the Controller localizes and navigates to.
 *
 * @param id  the thesis's location id or room number, or -1 when none is given
 * @param yaw heading in radians (the world file writes degrees)
 */
public record Place(String name, int id, String label, double x, double y, double yaw) {
    /** @return "name (id)" for messages */
    public String describe() {
        return id >= 0 ? name + " (" + id + ")" : name;
    }
}
