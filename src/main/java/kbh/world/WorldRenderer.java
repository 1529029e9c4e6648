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
    private static final Color WALL = new Color(60, 60, 60);
    private static final Color PLACE = new Color(20, 90, 200);
    private static final Color ROUTE = new Color(230, 130, 0);
    private static final Color ROBOT = new Color(200, 30, 30);
    private static final Color TRAJECTORY = new Color(0, 150, 60);
    private static final Color MARKER = new Color(150, 0, 150);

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
    private int imageWidth;
    private int imageHeight;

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

    /** Adds an event marker: a small cross with a caption. */
    public WorldRenderer withMarker(Point2 at, String text) {
        markers.add(new Marker(at, text));
        return this;
    }

    public BufferedImage render() {
        int w = (int) Math.ceil((bounds[2] - bounds[0]) * scale) + 2 * MARGIN;
        int h = (int) Math.ceil((bounds[3] - bounds[1]) * scale) + 2 * MARGIN;
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h);
        labels.clear();
        imageWidth = w;
        imageHeight = h;
        drawWalls(g);
        drawRoutes(g);
        for (Trajectory t : trajectories) {
            drawPolyline(g, t.points(), t.color(), new BasicStroke(2f));
        }
        drawPlaces(g);
        drawRobotStart(g);
        drawMarkers(g);
        g.dispose();
        return img;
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
        return MARGIN + (bounds[3] - y) * scale;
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
            drawPolyline(g, pts, ROUTE, new BasicStroke(1.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND,
                    1f, new float[] {6f, 4f}, 0f));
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
        RobotStart r = model.robot();
        double rad = 0.25 * scale;
        double x = px(r.x());
        double y = py(r.y());
        g.setColor(ROBOT);
        g.setStroke(new BasicStroke(2f));
        g.draw(new Ellipse2D.Double(x - rad, y - rad, 2 * rad, 2 * rad));
        g.draw(new Line2D.Double(x, y, x + 1.6 * rad * Math.cos(r.yaw()), y - 1.6 * rad * Math.sin(r.yaw())));
        g.setStroke(new BasicStroke(1f));
        label(g, "start", x, y + rad, ROBOT);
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
            boolean onImage = r.x >= 0 && r.y >= 0 && r.x + r.width <= imageWidth && r.y + r.height <= imageHeight;
            if (!onImage) {
                continue;
            }
            // The first free side wins; when none is free, the side that hides the least of earlier labels.
            long overlap = 0;
            for (java.awt.Rectangle l : labels) {
                java.awt.Rectangle i = r.intersection(l);
                overlap += i.isEmpty() ? 0 : (long) i.width * i.height;
            }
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
