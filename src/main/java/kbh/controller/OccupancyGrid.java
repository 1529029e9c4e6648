package kbh.controller;

import java.util.ArrayDeque;
import kbh.world.Box;
import kbh.world.WorldModel;

/**
 * The Controller's map for path planning: a grid of cells marking walls, with each cell's
 * distance to the nearest wall (a chamfer distance transform), so that the planner can keep the
 * robot's body clear and prefer the middle of corridors. Cells outside the world are walls.
 */
public final class OccupancyGrid {
    private final double resolution;
    private final double originX;
    private final double originY;
    private final int cols;
    private final int rows;
    private final boolean[] occupied;
    /** Distance from each cell centre to the nearest occupied cell centre, metres. */
    private final double[] clearance;

    /** Free space around a world with no walls at all, in metres. */
    static final double OPEN_WORLD_MARGIN = 2;

    public OccupancyGrid(WorldModel model, double resolution) {
        this.resolution = resolution;
        double[] b = model.bounds();
        // The map's edge counts as a wall; a world that walls itself in keeps that edge beyond its walls, but a
        // world without walls would have the robot and its goals on the edge, every goal unreachable.
        double margin = model.walls().isEmpty() ? OPEN_WORLD_MARGIN : 0;
        originX = b[0] - margin;
        originY = b[1] - margin;
        cols = Math.max(1, (int) Math.ceil((b[2] - b[0] + 2 * margin) / resolution));
        rows = Math.max(1, (int) Math.ceil((b[3] - b[1] + 2 * margin) / resolution));
        occupied = new boolean[cols * rows];
        for (Box box : model.walls()) {
            rasterize(box);
        }
        clearance = distanceTransform();
    }

    /** Marks every cell the box touches (conservative, so thin bitmap lines stay closed). */
    private void rasterize(Box b) {
        double[] c = b.corners();
        double minX = Math.min(Math.min(c[0], c[2]), Math.min(c[4], c[6]));
        double maxX = Math.max(Math.max(c[0], c[2]), Math.max(c[4], c[6]));
        double minY = Math.min(Math.min(c[1], c[3]), Math.min(c[5], c[7]));
        double maxY = Math.max(Math.max(c[1], c[3]), Math.max(c[5], c[7]));
        int c0 = Math.max(0, col(minX) - 1);
        int c1 = Math.min(cols - 1, col(maxX) + 1);
        int r0 = Math.max(0, row(minY) - 1);
        int r1 = Math.min(rows - 1, row(maxY) + 1);
        double cos = Math.cos(b.yaw());
        double sin = Math.sin(b.yaw());
        double half = resolution / 2;
        for (int r = r0; r <= r1; r++) {
            for (int q = c0; q <= c1; q++) {
                double dx = x(q) - b.cx();
                double dy = y(r) - b.cy();
                double lx = cos * dx + sin * dy;
                double ly = -sin * dx + cos * dy;
                if (Math.abs(lx) <= b.width() / 2 + half && Math.abs(ly) <= b.height() / 2 + half) {
                    occupied[r * cols + q] = true;
                }
            }
        }
    }

    private double[] distanceTransform() {
        double[] d = new double[cols * rows];
        java.util.Arrays.fill(d, Double.POSITIVE_INFINITY);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int i = 0; i < d.length; i++) {
            int q = i % cols;
            int r = i / cols;
            boolean edge = q == 0 || r == 0 || q == cols - 1 || r == rows - 1;
            if (occupied[i]) {
                d[i] = 0;
                queue.add(i);
            } else if (edge) {
                // The world's edge counts as a wall half a cell beyond the border cell.
                d[i] = resolution;
                queue.add(i);
            }
        }
        double diag = resolution * Math.sqrt(2);
        // Repeated relaxation from a FIFO queue (label-correcting) converges to the chamfer distance.
        while (!queue.isEmpty()) {
            int i = queue.poll();
            int q = i % cols;
            int r = i / cols;
            for (int dr = -1; dr <= 1; dr++) {
                for (int dq = -1; dq <= 1; dq++) {
                    int nq = q + dq;
                    int nr = r + dr;
                    if ((dq == 0 && dr == 0) || nq < 0 || nr < 0 || nq >= cols || nr >= rows) {
                        continue;
                    }
                    int n = nr * cols + nq;
                    double nd = d[i] + (dq != 0 && dr != 0 ? diag : resolution);
                    if (nd < d[n] - 1e-12) {
                        d[n] = nd;
                        queue.add(n);
                    }
                }
            }
        }
        return d;
    }

    public double resolution() {
        return resolution;
    }

    public int cols() {
        return cols;
    }

    public int rows() {
        return rows;
    }

    public int col(double x) {
        return (int) Math.floor((x - originX) / resolution);
    }

    public int row(double y) {
        return (int) Math.floor((y - originY) / resolution);
    }

    /** @return the x of a cell centre */
    public double x(int col) {
        return originX + (col + 0.5) * resolution;
    }

    public double y(int row) {
        return originY + (row + 0.5) * resolution;
    }

    public boolean inside(int col, int row) {
        return col >= 0 && row >= 0 && col < cols && row < rows;
    }

    public boolean occupied(int col, int row) {
        return !inside(col, row) || occupied[row * cols + col];
    }

    /** @return the distance from the cell to the nearest wall, 0 outside the world */
    public double clearance(int col, int row) {
        return inside(col, row) ? clearance[row * cols + col] : 0;
    }

    /** @return the distance from the point to the nearest wall */
    public double clearanceAt(double px, double py) {
        return clearance(col(px), row(py));
    }
}
