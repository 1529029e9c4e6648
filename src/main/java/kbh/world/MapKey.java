package kbh.world;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

/**
 * The frame of a drawn map: a title above it, and below it a scale bar, a key to every kind of mark
 * on the picture, and the numbered events its markers stand for. A picture must explain itself:
 * before, the markers' numbers were explained only on standard error, and the dashed orange line,
 * the dots and the distances not at all.
 */
final class MapKey {
    static final int TITLE_HEIGHT = 26;
    private static final int LINE = 15;
    private static final int PAD = 8;
    /** Events listed under the map at most; the rest are counted (all are on standard error). */
    static final int MAX_EVENTS = 40;

    /** One entry of the key: how the mark is drawn, and what it means. */
    enum Mark {
        WALL, PLACE, ROUTE, ROBOT_START, PATH, EVENT
    }

    record Entry(Mark mark, String meaning) {
    }

    private final String title;
    private final List<Entry> entries;
    private final List<String> events;
    private final double pixelsPerMetre;

    MapKey(String title, List<Entry> entries, List<String> events, double pixelsPerMetre) {
        this.title = title;
        this.entries = List.copyOf(entries);
        this.events = List.copyOf(events);
        this.pixelsPerMetre = pixelsPerMetre;
    }

    /** @return the height of the band under the map, for an image this wide */
    int bottomHeight(int width) {
        int keyRows = (entries.size() + 1) / 2 + 1; // two entries a row, and the scale bar
        return PAD + keyRows * LINE + eventLines(width).size() * LINE + PAD;
    }

    void drawTitle(Graphics2D g) {
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 13));
        g.setColor(Color.BLACK);
        g.drawString(title, PAD, TITLE_HEIGHT - 8);
    }

    /** Draws the band under the map, starting at y = top. */
    void drawBottom(Graphics2D g, int top, int width) {
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        int y = top + PAD + LINE - 4;
        drawScaleBar(g, PAD, y);
        y += LINE;
        int column = Math.max(200, width / 2);
        for (int i = 0; i < entries.size(); i++) {
            int x = PAD + (i % 2) * column;
            drawEntry(g, entries.get(i), x, y);
            if (i % 2 == 1 || i == entries.size() - 1) {
                y += LINE;
            }
        }
        g.setColor(WorldRenderer.MARKER);
        for (String line : eventLines(width)) {
            g.drawString(line, PAD, y);
            y += LINE;
        }
    }

    private void drawScaleBar(Graphics2D g, int x, int y) {
        double metres = niceLength(120 / pixelsPerMetre);
        int len = (int) Math.round(metres * pixelsPerMetre);
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(2f));
        g.draw(new Line2D.Double(x, y - 4, x + len, y - 4));
        g.draw(new Line2D.Double(x, y - 8, x, y));
        g.draw(new Line2D.Double(x + len, y - 8, x + len, y));
        g.setStroke(new BasicStroke(1f));
        String m = metres >= 1 ? String.format(java.util.Locale.ROOT, "%.0f m", metres)
                : String.format(java.util.Locale.ROOT, "%.1f m", metres);
        g.drawString(m + "   (x grows to the right and y upwards, as in the world file)", x + len + 6, y);
    }

    /** @return 1, 2 or 5 times a power of ten, at most the given length */
    static double niceLength(double atMost) {
        double p = Math.pow(10, Math.floor(Math.log10(atMost)));
        for (double f : new double[] {5, 2, 1}) {
            if (f * p <= atMost) {
                return f * p;
            }
        }
        return p;
    }

    private static void drawEntry(Graphics2D g, Entry e, int x, int y) {
        int cy = y - 4;
        switch (e.mark()) {
            case WALL -> {
                g.setColor(WorldRenderer.WALL);
                g.fillRect(x, cy - 3, 18, 6);
            }
            case PLACE -> {
                g.setColor(WorldRenderer.PLACE);
                g.fill(new Ellipse2D.Double(x + 6, cy - 3, 6, 6));
            }
            case ROUTE -> {
                g.setColor(WorldRenderer.ROUTE);
                g.setStroke(WorldRenderer.ROUTE_STROKE);
                g.draw(new Line2D.Double(x, cy, x + 12, cy));
                g.setStroke(new BasicStroke(1f));
                g.fill(new Ellipse2D.Double(x + 13, cy - 3, 6, 6));
            }
            case ROBOT_START -> {
                g.setColor(WorldRenderer.ROBOT);
                g.setStroke(new BasicStroke(2f));
                g.draw(new Ellipse2D.Double(x + 3, cy - 5, 10, 10));
                g.draw(new Line2D.Double(x + 8, cy, x + 18, cy));
                g.setStroke(new BasicStroke(1f));
            }
            case PATH -> {
                g.setColor(WorldRenderer.TRAJECTORY);
                g.setStroke(new BasicStroke(2f));
                g.draw(new Line2D.Double(x, cy, x + 18, cy));
                g.draw(new Line2D.Double(x + 18, cy, x + 13, cy - 4));
                g.draw(new Line2D.Double(x + 18, cy, x + 13, cy + 4));
                g.setStroke(new BasicStroke(1f));
            }
            case EVENT -> {
                g.setColor(WorldRenderer.MARKER);
                g.setStroke(new BasicStroke(2f));
                g.draw(new Line2D.Double(x + 5, cy - 4, x + 13, cy + 4));
                g.draw(new Line2D.Double(x + 5, cy + 4, x + 13, cy - 4));
                g.setStroke(new BasicStroke(1f));
            }
            default -> throw new IllegalStateException("no drawing for " + e.mark());
        }
        g.setColor(Color.BLACK);
        g.drawString(e.meaning(), x + 24, y);
    }

    /** @return the numbered events, wrapped to the width, at most MAX_EVENTS of them */
    private List<String> eventLines(int width) {
        FontMetrics fm = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB).createGraphics()
                .getFontMetrics(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
        List<String> out = new ArrayList<>();
        int shown = Math.min(events.size(), MAX_EVENTS);
        for (int i = 0; i < shown; i++) {
            out.addAll(wrap(events.get(i), fm, width - 2 * PAD));
        }
        if (events.size() > shown) {
            out.add("... and " + (events.size() - shown) + " more events (all are listed on standard error)");
        }
        return out;
    }

    private static List<String> wrap(String text, FontMetrics fm, int width) {
        List<String> lines = new ArrayList<>();
        StringBuilder line = new StringBuilder();
        for (String word : text.split(" ")) {
            String next = line.length() == 0 ? word : line + " " + word;
            if (fm.stringWidth(next) > width && line.length() > 0) {
                lines.add(line.toString());
                line = new StringBuilder("    " + word);
            } else {
                line = new StringBuilder(next);
            }
        }
        lines.add(line.toString());
        return lines;
    }
}
