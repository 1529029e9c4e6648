package kbh.controller;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import java.util.function.IntPredicate;
import kbh.world.Point2;

/**
 * The Controller's global navigation: A* over the occupancy grid, inflated by the robot's radius
 * plus a margin and weighted to stay away from walls, then pruned to line-of-sight waypoints.
 */
public final class PathPlanner {
    /** Cells closer than this to a wall are closed to the robot's centre. */
    public static final double INFLATION = 0.33;
    /** Within this distance of a wall a cell costs more, so paths keep to the middle of corridors. */
    private static final double NEAR_WALL = 1.0;
    private static final double NEAR_WALL_WEIGHT = 4.0;
    /** Pruned segments keep at least this clearance, or the A* path's own clearance where it is less. */
    private static final double PRUNE_CLEARANCE = 0.6;
    /** How far to look for a free cell when the start or goal lies in the inflated zone. */
    private static final double SNAP_RADIUS = 0.45;

    /** Around an obstacle seen by the laser but not on the map (a person), cells are closed this far. */
    public static final double OBSTACLE_INFLATION = 0.4;
    private final OccupancyGrid grid;
    /** Cells closed for the plan being computed (people standing in the way), or null. */
    private boolean[] overlay;

    /** Tells the places a search looks for. */
    @FunctionalInterface
    public interface PlaceTest {
        boolean wanted(double x, double y);
    }

    public PathPlanner(OccupancyGrid grid) {
        this.grid = grid;
    }

    public OccupancyGrid grid() {
        return grid;
    }

    /** @return whether the robot's centre may be in this cell */
    public boolean free(int c, int r) {
        return grid.inside(c, r) && !grid.occupied(c, r) && grid.clearance(c, r) >= INFLATION
                && (overlay == null || !overlay[r * grid.cols() + c]);
    }

    /**
     * Plans around extra obstacles too (laser points of people standing in the way); cells
     * near the start stay open so the robot can always leave.
     */
    public Optional<List<Point2>> plan(double sx, double sy, double gx, double gy, List<Point2> obstacles) {
        if (obstacles.isEmpty()) {
            return plan(sx, sy, gx, gy);
        }
        overlay = closedAround(obstacles, sx, sy);
        try {
            return plan(sx, sy, gx, gy);
        } finally {
            overlay = null;
        }
    }

    /**
     * Plans to the nearest place (by path cost) that the caller wants, around extra obstacles:
     * where to step aside when a person needs the way.
     *
     * @param wanted  which free cell centres are places to go to
     * @param maxPath the longest path searched, in metres of the planner's cost (a metre near a wall costs more)
     * @return waypoints from (sx, sy) to the nearest wanted place, or empty when none is that near
     */
    public Optional<List<Point2>> planToNearest(double sx, double sy, List<Point2> obstacles,
            PlaceTest wanted, double maxPath) {
        overlay = obstacles.isEmpty() ? null : closedAround(obstacles, sx, sy);
        try {
            int[] start = snap(grid.col(sx), grid.row(sy));
            if (start == null) {
                return Optional.empty();
            }
            double maxCost = maxPath / grid.resolution();
            // Dijkstra (no heuristic): the first wanted cell popped is the nearest one.
            List<int[]> cells = search(start, i -> wanted.wanted(grid.x(i % grid.cols()), grid.y(i / grid.cols())),
                    (c, r) -> 0.0, maxCost);
            if (cells == null) {
                return Optional.empty();
            }
            int[] end = cells.get(cells.size() - 1);
            return Optional.of(waypoints(cells, grid.x(end[0]), grid.y(end[1])));
        } finally {
            overlay = null;
        }
    }

    /** @return the cells closed around the obstacles, except near the start so the robot can always leave */
    private boolean[] closedAround(List<Point2> obstacles, double sx, double sy) {
        boolean[] closed = new boolean[grid.cols() * grid.rows()];
        int reach = (int) Math.ceil(OBSTACLE_INFLATION / grid.resolution());
        for (Point2 o : obstacles) {
            int oc = grid.col(o.x());
            int or = grid.row(o.y());
            for (int r = or - reach; r <= or + reach; r++) {
                for (int c = oc - reach; c <= oc + reach; c++) {
                    if (grid.inside(c, r) && Math.hypot(grid.x(c) - o.x(), grid.y(r) - o.y()) <= OBSTACLE_INFLATION
                            && Math.hypot(grid.x(c) - sx, grid.y(r) - sy) > 0.3) {
                        closed[r * grid.cols() + c] = true;
                    }
                }
            }
        }
        return closed;
    }

    /**
     * @return waypoints from (sx, sy) to (gx, gy), the last being the goal itself; empty when no path exists
     */
    public Optional<List<Point2>> plan(double sx, double sy, double gx, double gy) {
        int[] start = snap(grid.col(sx), grid.row(sy));
        int[] goal = snap(grid.col(gx), grid.row(gy));
        if (start == null || goal == null) {
            return Optional.empty();
        }
        int t = goal[1] * grid.cols() + goal[0];
        List<int[]> cells = search(start, i -> i == t, (c, r) -> heuristic(c, r, goal), Double.POSITIVE_INFINITY);
        if (cells == null) {
            return Optional.empty();
        }
        return Optional.of(waypoints(cells, gx, gy));
    }

    /** @return the pruned path's turning points after the start, then (gx, gy) */
    private List<Point2> waypoints(List<int[]> cells, double gx, double gy) {
        List<Point2> out = new ArrayList<>();
        List<int[]> pruned = prune(cells);
        for (int i = 1; i < pruned.size() - 1; i++) {
            out.add(new Point2(grid.x(pruned.get(i)[0]), grid.y(pruned.get(i)[1])));
        }
        out.add(new Point2(gx, gy));
        return out;
    }

    /** @return the nearest free cell within {@link #SNAP_RADIUS}, or null */
    private int[] snap(int c, int r) {
        if (free(c, r)) {
            return new int[] {c, r};
        }
        int reach = (int) Math.ceil(SNAP_RADIUS / grid.resolution());
        int[] best = null;
        double bestD = Double.MAX_VALUE;
        for (int dr = -reach; dr <= reach; dr++) {
            for (int dc = -reach; dc <= reach; dc++) {
                double d = Math.hypot(dc, dr);
                if (d <= reach && d < bestD && free(c + dc, r + dr)) {
                    bestD = d;
                    best = new int[] {c + dc, r + dr};
                }
            }
        }
        return best;
    }

    private double cellCost(int c, int r) {
        double clear = grid.clearance(c, r);
        return 1 + NEAR_WALL_WEIGHT * Math.max(0, (NEAR_WALL - clear) / NEAR_WALL);
    }

    /** Cost-to-go estimate of a cell, in cells. */
    private interface Heuristic {
        double of(int c, int r);
    }

    /**
     * A* from start until a cell passes the goal test, over free cells, no further than maxCost.
     *
     * @return the cells from start to the goal found, or null
     */
    private List<int[]> search(int[] start, IntPredicate isGoal, Heuristic h, double maxCost) {
        int cols = grid.cols();
        int n = cols * grid.rows();
        double[] g = new double[n];
        Arrays.fill(g, Double.POSITIVE_INFINITY);
        int[] parent = new int[n];
        boolean[] closed = new boolean[n];
        MinHeap open = new MinHeap();
        int s = start[1] * cols + start[0];
        g[s] = 0;
        parent[s] = -1;
        open.push(s, h.of(start[0], start[1]));
        while (!open.isEmpty()) {
            int cur = open.pop();
            if (closed[cur]) {
                continue;
            }
            if (isGoal.test(cur)) {
                List<int[]> path = new ArrayList<>();
                for (int i = cur; i != -1; i = parent[i]) {
                    path.add(new int[] {i % cols, i / cols});
                }
                Collections.reverse(path);
                return path;
            }
            closed[cur] = true;
            int c = cur % cols;
            int r = cur / cols;
            for (int dr = -1; dr <= 1; dr++) {
                for (int dc = -1; dc <= 1; dc++) {
                    if (dc == 0 && dr == 0) {
                        continue;
                    }
                    int nc = c + dc;
                    int nr = r + dr;
                    // no corner cutting: a diagonal move needs both side cells free
                    if (!free(nc, nr) || (dc != 0 && dr != 0 && (!free(c + dc, r) || !free(c, r + dr)))) {
                        continue;
                    }
                    int ni = nr * cols + nc;
                    if (closed[ni]) {
                        continue;
                    }
                    double step = (dc != 0 && dr != 0 ? Math.sqrt(2) : 1) * cellCost(nc, nr);
                    double ng = g[cur] + step;
                    if (ng < g[ni] && ng <= maxCost) {
                        g[ni] = ng;
                        parent[ni] = cur;
                        open.push(ni, ng + h.of(nc, nr));
                    }
                }
            }
        }
        return null;
    }

    private static double heuristic(int c, int r, int[] goal) {
        int dx = Math.abs(c - goal[0]);
        int dy = Math.abs(r - goal[1]);
        return Math.max(dx, dy) + (Math.sqrt(2) - 1) * Math.min(dx, dy);
    }

    /** Keeps only the cells where the path must turn, never cutting closer to a wall than the A* path did. */
    private List<int[]> prune(List<int[]> cells) {
        List<int[]> out = new ArrayList<>();
        int i = 0;
        out.add(cells.get(0));
        while (i < cells.size() - 1) {
            int best = i + 1;
            double minClear = Double.MAX_VALUE;
            for (int j = i + 1; j < cells.size(); j++) {
                minClear = Math.min(minClear, grid.clearance(cells.get(j)[0], cells.get(j)[1]));
                double need = Math.min(PRUNE_CLEARANCE, minClear) - 1e-9;
                if (!lineClear(cells.get(i), cells.get(j), need)) {
                    break;
                }
                best = j;
            }
            out.add(cells.get(best));
            i = best;
        }
        return out;
    }

    private boolean lineClear(int[] a, int[] b, double need) {
        int steps = Math.max(Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1])) * 2;
        for (int k = 0; k <= steps; k++) {
            double f = steps == 0 ? 0 : (double) k / steps;
            int c = (int) Math.round(a[0] + f * (b[0] - a[0]));
            int r = (int) Math.round(a[1] + f * (b[1] - a[1]));
            if (!free(c, r) || grid.clearance(c, r) < need) {
                return false;
            }
        }
        return true;
    }

    /** A binary heap of cell indices by priority; ties broken by index so runs repeat exactly. */
    private static final class MinHeap {
        private int[] items = new int[1024];
        private double[] keys = new double[1024];
        private int size;

        boolean isEmpty() {
            return size == 0;
        }

        void push(int item, double key) {
            if (size == items.length) {
                items = Arrays.copyOf(items, size * 2);
                keys = Arrays.copyOf(keys, size * 2);
            }
            int i = size++;
            items[i] = item;
            keys[i] = key;
            while (i > 0) {
                int p = (i - 1) / 2;
                if (!less(i, p)) {
                    break;
                }
                swap(i, p);
                i = p;
            }
        }

        int pop() {
            int top = items[0];
            size--;
            items[0] = items[size];
            keys[0] = keys[size];
            int i = 0;
            while (true) {
                int l = 2 * i + 1;
                int r = l + 1;
                int m = i;
                if (l < size && less(l, m)) {
                    m = l;
                }
                if (r < size && less(r, m)) {
                    m = r;
                }
                if (m == i) {
                    break;
                }
                swap(i, m);
                i = m;
            }
            return top;
        }

        private boolean less(int a, int b) {
            return keys[a] < keys[b] || (keys[a] == keys[b] && items[a] < items[b]);
        }

        private void swap(int a, int b) {
            int ti = items[a];
            items[a] = items[b];
            items[b] = ti;
            double tk = keys[a];
            keys[a] = keys[b];
            keys[b] = tk;
        }
    }
}
