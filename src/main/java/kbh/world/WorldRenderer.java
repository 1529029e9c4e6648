package kbh.world;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;

/**
 * Draws a world as a PNG (the picture Stage's window gave the thesis's Fig. 5.2-1 and 5.3-1):
 * walls, labelled places, people's routes and the robot's start, optionally with a driven
 * trajectory and event markers on top (for {@code kbh goto --png} and the scenario runner).
 */
public final class WorldRenderer {
    static {
        // Rendering needs no display; set before the first AWT class loads.
        System.setProperty("java.awt.headless", "true");
    }

    private static final int MARGIN = 30;
    static final Color WALL = new Color(60, 60, 60);
    static final Color PLACE = new Color(20, 90, 200);
    static final Color ROUTE = new Color(230, 130, 0);
    static final Color ROBOT = new Color(200, 30, 30);
    static final Color TRAJECTORY = new Color(0, 150, 60);
    static final Color MARKER = new Color(150, 0, 150);
    static final BasicStroke ROUTE_STROKE = new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND,
            1f, new float[] {6f, 4f}, 0f);
    /** Metres of driven path between two arrows that show its direction. */
    private static final double ARROW_EVERY = 4.0;

    private record Trajectory(List<Point2> points, Color color) {
    }

    private record Marker(Point2 at, String text) {
    }

    private final WorldModel model;
    private final double scale;
    private final List<Trajectory> trajectories = new ArrayList<>();
    private final List<Marker> markers = new ArrayList<>();
    private final double[] bounds;
    /** Label boxes drawn so far in the current render. */
    private final List<java.awt.Rectangle> labels = new ArrayList<>();
    /** The walls' boxes on the image: a label is put where it hides the least of them. */
    private final List<java.awt.Rectangle> wallBoxes = new ArrayList<>();
    private final List<String> events = new ArrayList<>();
    private String title;
    private int imageWidth;
    private int mapTop;
    private int mapBottom;

    /** @param pixelsPerMetre drawing scale, e.g. 25 */
    public WorldRenderer(WorldModel model, double pixelsPerMetre) {
        this.model = model;
        this.scale = pixelsPerMetre;
        this.bounds = model.bounds();
    }

    public WorldRenderer(WorldModel model) {
        this(model, 25);
    }

    /** Adds a driven path, drawn as a green line. */
    public WorldRenderer withTrajectory(List<Point2> points) {
        return withTrajectory(points, TRAJECTORY);
    }

    public WorldRenderer withTrajectory(List<Point2> points, Color color) {
        trajectories.add(new Trajectory(List.copyOf(points), color));
        return this;
    }

    /** Sets the title drawn above the map (default: the world file and its size). */
    public WorldRenderer withTitle(String text) {
        this.title = text;
        return this;
    }

    /** Adds the numbered events the markers stand for, listed under the map. */
    public WorldRenderer withEvents(List<String> lines) {
        events.addAll(lines);
        return this;
    }

    /** Adds an event marker: a small cross with a caption. */
    public WorldRenderer withMarker(Point2 at, String text) {
        markers.add(new Marker(at, text));
        return this;
    }

    public BufferedImage render() {
        int w = (int) Math.ceil((bounds[2] - bounds[0]) * scale) + 2 * MARGIN;
        int mapHeight = (int) Math.ceil((bounds[3] - bounds[1]) * scale) + 2 * MARGIN;
        MapKey key = key();
        mapTop = MapKey.TITLE_HEIGHT;
        mapBottom = mapTop + mapHeight;
        int h = mapBottom + key.bottomHeight(w);
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h);
        labels.clear();
        wallBoxes.clear();
        imageWidth = w;
        drawWalls(g);
        drawRoutes(g);
        for (Trajectory t : trajectories) {
            drawPolyline(g, t.points(), t.color(), new BasicStroke(2f));
            drawDirection(g, t);
        }
        drawPlaces(g);
        drawRobotStart(g);
        drawMarkers(g);
        g.setColor(new Color(200, 200, 200));
        g.drawLine(0, mapBottom, w, mapBottom);
        key.drawTitle(g);
        key.drawBottom(g, mapBottom, w);
        g.dispose();
        return img;
    }

    /** @return the key to what this picture shows: only the kinds of mark it holds */
    private MapKey key() {
        List<MapKey.Entry> entries = new ArrayList<>();
        entries.add(new MapKey.Entry(MapKey.Mark.WALL, "wall"));
        entries.add(new MapKey.Entry(MapKey.Mark.PLACE, "place: its name and id (the id the Policy-Base uses)"));
        if (!model.people().isEmpty()) {
            List<String> names = model.people().stream().map(PersonSpec::name).toList();
            entries.add(new MapKey.Entry(MapKey.Mark.ROUTE, "a walking person's route (dashed) and start: "
                    + String.join(", ", names)));
        }
        entries.add(new MapKey.Entry(MapKey.Mark.ROBOT_START, "the robot's start and heading"));
        if (!trajectories.isEmpty()) {
            entries.add(new MapKey.Entry(MapKey.Mark.PATH, "the path the robot drove; an arrow every "
                    + (int) ARROW_EVERY + " m shows its direction"));
        }
        if (!markers.isEmpty()) {
            entries.add(new MapKey.Entry(MapKey.Mark.EVENT, events.isEmpty() ? "where the robot ended"
                    : "an event, numbered as listed below"));
        }
        double width = bounds[2] - bounds[0];
        double height = bounds[3] - bounds[1];
        String heading = title != null ? title : model.source().getFileName() + String.format(java.util.Locale.ROOT,
                " (%.1f m by %.1f m)", width, height);
        return new MapKey(heading, entries, events, scale);
    }

    /** Small arrowheads along a driven path, so that legs that share a corridor show their direction. */
    private void drawDirection(Graphics2D g, Trajectory t) {
        List<Point2> pts = t.points();
        double run = 0;
        g.setColor(t.color());
        g.setStroke(new BasicStroke(2f));
        for (int i = 1; i < pts.size(); i++) {
            Point2 a = pts.get(i - 1);
            Point2 b = pts.get(i);
            double d = Math.hypot(b.x() - a.x(), b.y() - a.y());
            run += d;
            if (run < ARROW_EVERY || d < 1e-6) {
                continue;
            }
            run = 0;
            double ang = Math.atan2(-(b.y() - a.y()), b.x() - a.x()); // image y grows downwards
            double x = px(b.x());
            double y = py(b.y());
            for (double side : new double[] {-1, 1}) {
                double back = ang + Math.PI + side * Math.toRadians(28);
                g.draw(new Line2D.Double(x, y, x + 7 * Math.cos(back), y + 7 * Math.sin(back)));
            }
        }
        g.setStroke(new BasicStroke(1f));
    }

    public void write(Path png) throws IOException {
        Path parent = png.toAbsolutePath().getParent();
        // A mistyped folder is an error, not a folder made somewhere (at the filesystem's root, say).
        if (parent != null && !java.nio.file.Files.isDirectory(parent)) {
            throw new java.nio.file.NoSuchFileException(png.toString(), null,
                    "the folder " + parent + " does not exist; create it first");
        }
        // Open the file ourselves: ImageIO prints its own stack trace when it cannot, and we want one line.
        try (var out = java.nio.file.Files.newOutputStream(png)) {
            ImageIO.write(render(), "png", out);
        }
    }

    private double px(double x) {
        return MARGIN + (x - bounds[0]) * scale;
    }

    private double py(double y) {
        return mapTop + MARGIN + (bounds[3] - y) * scale;
    }

    private void drawWalls(Graphics2D g) {
        g.setColor(WALL);
        for (Box b : model.walls()) {
            double[] c = b.corners();
            Path2D.Double p = new Path2D.Double();
            p.moveTo(px(c[0]), py(c[1]));
            for (int i = 2; i < 8; i += 2) {
                p.lineTo(px(c[i]), py(c[i + 1]));
            }
            p.closePath();
            wallBoxes.add(p.getBounds());
            g.fill(p);
            g.draw(p); // thin bitmap lines stay visible when smaller than a pixel
        }
    }

    private void drawRoutes(Graphics2D g) {
        for (PersonSpec person : model.people()) {
            List<Point2> pts = new ArrayList<>();
            person.route().forEach(p -> pts.add(new Point2(p[0], p[1])));
            if (person.loop() && pts.size() > 2) {
                pts.add(pts.get(0));
            }
            drawPolyline(g, pts, ROUTE, ROUTE_STROKE);
            Point2 start = pts.get(0);
            double r = person.radius() * scale;
            g.setColor(ROUTE);
            g.fill(new Ellipse2D.Double(px(start.x()) - r, py(start.y()) - r, 2 * r, 2 * r));
            label(g, person.name(), px(start.x()) + r, py(start.y()) + r, ROUTE);
        }
    }

    private void drawPolyline(Graphics2D g, List<Point2> pts, Color color, BasicStroke stroke) {
        if (pts.size() < 2) {
            return;
        }
        Path2D.Double p = new Path2D.Double();
        p.moveTo(px(pts.get(0).x()), py(pts.get(0).y()));
        for (int i = 1; i < pts.size(); i++) {
            p.lineTo(px(pts.get(i).x()), py(pts.get(i).y()));
        }
        g.setColor(color);
        g.setStroke(stroke);
        g.draw(p);
        g.setStroke(new BasicStroke(1f));
    }

    private void drawRobotStart(Graphics2D g) {
        // A fleet's robots each under their name; the one robot of a world as its start.
        for (RobotStart r : model.robots()) {
            drawRobotStart(g, r, model.robots().size() == 1 ? "start" : r.name());
        }
    }

    private void drawRobotStart(Graphics2D g, RobotStart r, String name) {
        double rad = 0.25 * scale;
        double x = px(r.x());
        double y = py(r.y());
        g.setColor(ROBOT);
        g.setStroke(new BasicStroke(2f));
        g.draw(new Ellipse2D.Double(x - rad, y - rad, 2 * rad, 2 * rad));
        g.draw(new Line2D.Double(x, y, x + 1.6 * rad * Math.cos(r.yaw()), y - 1.6 * rad * Math.sin(r.yaw())));
        g.setStroke(new BasicStroke(1f));
        label(g, name, x, y + rad, ROBOT);
    }

    private void drawPlaces(Graphics2D g) {
        // Aliases at one spot (westCorridorLeft = hospitalEntrance) share one label.
        java.util.Map<String, String> texts = new java.util.LinkedHashMap<>();
        java.util.Map<String, Place> at = new java.util.LinkedHashMap<>();
        for (Place p : model.places()) {
            String key = Math.round(p.x() * 100) + "," + Math.round(p.y() * 100);
            String text = p.id() >= 0 && !p.name().equals(Integer.toString(p.id())) ? p.name() + " " + p.id() : p.name();
            texts.merge(key, text, (a, b) -> a + " = " + b.replaceAll(" \\d+$", ""));
            at.putIfAbsent(key, p);
        }
        for (var e : at.entrySet()) {
            double x = px(e.getValue().x());
            double y = py(e.getValue().y());
            g.setColor(PLACE);
            g.fill(new Ellipse2D.Double(x - 3, y - 3, 6, 6));
            label(g, texts.get(e.getKey()), x, y, PLACE);
        }
    }

    private void drawMarkers(Graphics2D g) {
        for (Marker m : markers) {
            double x = px(m.at().x());
            double y = py(m.at().y());
            g.setColor(MARKER);
            g.setStroke(new BasicStroke(2f));
            g.draw(new Line2D.Double(x - 5, y - 5, x + 5, y + 5));
            g.draw(new Line2D.Double(x - 5, y + 5, x + 5, y - 5));
            g.setStroke(new BasicStroke(1f));
            label(g, m.text(), x, y, MARKER);
        }
    }

    private static long covered(java.awt.Rectangle r, List<java.awt.Rectangle> boxes) {
        long area = 0;
        for (java.awt.Rectangle b : boxes) {
            if (r.intersects(b)) {
                java.awt.Rectangle i = r.intersection(b);
                area += (long) i.width * i.height;
            }
        }
        return area;
    }

    /**
     * Text on a translucent white box beside the anchor point, on the first side where it does
     * not cover an earlier label, so that neighbouring corridor points stay legible.
     */
    private void label(Graphics2D g, String text, double ax, double ay, Color color) {
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        FontMetrics fm = g.getFontMetrics();
        int w = fm.stringWidth(text) + 2;
        int h = fm.getHeight();
        double[][] offsets = {{5, -4}, {5, 14}, {-w - 5, -4}, {-w - 5, 14}, {5, -16}, {5, 26}, {-w / 2.0, -10},
            {-w / 2.0, 20}, {-w / 2.0, -22}, {-w / 2.0, 32}, {5, -28}, {5, 38}, {-w - 5, -28}, {-w - 5, 38}};
        java.awt.Rectangle chosen = null;
        double bx = 0;
        double by = 0;
        long leastOverlap = Long.MAX_VALUE;
        for (double[] o : offsets) {
            java.awt.Rectangle r = new java.awt.Rectangle((int) (ax + o[0]) - 1, (int) (ay + o[1]) - fm.getAscent(), w, h);
            boolean onImage = r.x >= 0 && r.y >= mapTop && r.x + r.width <= imageWidth && r.y + r.height <= mapBottom;
            if (!onImage) {
                continue;
            }
            // The first free side wins; when none is free, the side that hides the least of earlier labels.
            // Hiding another label is worse than lying over a wall, which is worse than a free spot.
            long overlap = 4 * covered(r, labels) + covered(r, wallBoxes);
            if (overlap < leastOverlap) {
                leastOverlap = overlap;
                chosen = r;
                bx = ax + o[0];
                by = ay + o[1];
            }
            if (overlap == 0) {
                break;
            }
        }
        if (chosen == null) {
            bx = ax + offsets[0][0];
            by = ay + offsets[0][1];
            chosen = new java.awt.Rectangle((int) bx - 1, (int) by - fm.getAscent(), w, h);
        }
        labels.add(chosen);
        g.setColor(new Color(255, 255, 255, 210));
        g.fill(chosen);
        g.setColor(color);
        g.drawString(text, (float) bx, (float) by);
    }
}
