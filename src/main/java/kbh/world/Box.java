package kbh.world;

/** A static rectangular obstacle (a Stage box {@code model} or a merged run of floor-plan pixels), centre and size in metres, yaw in radians. */
public record Box(double cx, double cy, double width, double height, double yaw) {
    /** @return the four corners, counter-clockwise, as x0,y0,x1,y1,... */
    public double[] corners() {
        double c = Math.cos(yaw);
        double s = Math.sin(yaw);
        double hw = width / 2;
        double hh = height / 2;
        double[] local = {-hw, -hh, hw, -hh, hw, hh, -hw, hh};
        double[] out = new double[8];
        for (int i = 0; i < 8; i += 2) {
            out[i] = cx + c * local[i] - s * local[i + 1];
            out[i + 1] = cy + s * local[i] + c * local[i + 1];
        }
        return out;
    }

    /** @return true when the point lies inside the box (or on its edge) */
    public boolean contains(double x, double y) {
        double c = Math.cos(-yaw);
        double s = Math.sin(-yaw);
        double lx = c * (x - cx) - s * (y - cy);
        double ly = s * (x - cx) + c * (y - cy);
        return Math.abs(lx) <= width / 2 && Math.abs(ly) <= height / 2;
    }
}
