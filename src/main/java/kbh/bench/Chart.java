package kbh.bench;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Stroke;
import java.awt.geom.AffineTransform;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;

/**
 * A line chart drawn with Java2D (headless): axes with units, ticks, a legend
 * and a title; linear or logarithmic axes. Enough for the benchmark figures,
 * nothing more.
 */
final class Chart {
    /** Colours for the series, distinguishable in print. */
    static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0x9467bd), new Color(0xff7f0e), new Color(0x8c564b), new Color(0xe377c2), new Color(0x17becf)};

    /** One line: points (x, y) joined in x order; reference lines are dashed and without markers. */
    record Series(String name, List<double[]> points, Color color, boolean reference, float[] dash) {
    }

    private final String title;
    private final String xLabel;
    private final String yLabel;
    private final boolean logX;
    private final boolean logY;
    private final List<Series> series = new ArrayList<>();

    Chart(String title, String xLabel, String yLabel, boolean logX, boolean logY) {
        this.title = title;
        this.xLabel = xLabel;
        this.yLabel = yLabel;
        this.logX = logX;
        this.logY = logY;
    }

    Chart add(String name, List<double[]> points) {
        series.add(new Series(name, points, PALETTE[(int) series.stream().filter(s -> !s.reference()).count()
                % PALETTE.length], false, null));
        return this;
    }

    Chart reference(String name, List<double[]> points, Color color, float[] dash) {
        series.add(new Series(name, points, color, true, dash));
        return this;
    }

    /** Draws panels side by side and writes a PNG. */
    static void save(Path file, int panelWidth, int panelHeight, List<Chart> panels) {
        BufferedImage img = new BufferedImage(panelWidth * panels.size(), panelHeight, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        for (int i = 0; i < panels.size(); i++) {
            panels.get(i).draw(g, i * panelWidth, 0, panelWidth, panelHeight);
        }
        g.dispose();
        try {
            ImageIO.write(img, "png", file.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file, e);
        }
    }

    private void draw(Graphics2D g, int ox, int oy, int w, int h) {
        int left = ox + 78;
        int right = ox + w - 18;
        int top = oy + 44;
        int bottom = oy + h - 58;
        double[] xr = range(true);
        double[] yr = range(false);
        Font base = new Font(Font.SANS_SERIF, Font.PLAIN, 13);
        g.setFont(base.deriveFont(Font.BOLD, 15f));
        FontMetrics fm = g.getFontMetrics();
        g.setColor(Color.BLACK);
        g.drawString(title, ox + (w - fm.stringWidth(title)) / 2, oy + 24);
        g.setFont(base);
        fm = g.getFontMetrics();
        // grid and ticks
        for (double[] t : ticks(xr, logX)) {
            int px = (int) Math.round(map(t[0], xr, logX, left, right));
            boolean major = t[1] > 0;
            if (major) {
                g.setColor(new Color(0xE6E6E6));
                g.drawLine(px, top, px, bottom);
                g.setColor(Color.BLACK);
                String s = label(t[0]);
                g.drawString(s, px - fm.stringWidth(s) / 2, bottom + 18);
            }
            g.setColor(Color.BLACK);
            g.drawLine(px, bottom, px, bottom + (major ? 6 : 3));
        }
        for (double[] t : ticks(yr, logY)) {
            int py = (int) Math.round(map(t[0], yr, logY, bottom, top));
            boolean major = t[1] > 0;
            if (major) {
                g.setColor(new Color(0xE6E6E6));
                g.drawLine(left, py, right, py);
                g.setColor(Color.BLACK);
                String s = label(t[0]);
                g.drawString(s, left - 9 - fm.stringWidth(s), py + fm.getAscent() / 2 - 1);
            }
            g.setColor(Color.BLACK);
            g.drawLine(left - (major ? 6 : 3), py, left, py);
        }
        g.setColor(Color.BLACK);
        g.drawRect(left, top, right - left, bottom - top);
        g.drawString(xLabel, (left + right - fm.stringWidth(xLabel)) / 2, bottom + 40);
        AffineTransform saved = g.getTransform();
        g.rotate(-Math.PI / 2);
        g.drawString(yLabel, -(top + bottom + fm.stringWidth(yLabel)) / 2, ox + 20);
        g.setTransform(saved);
        // lines
        Stroke solid = new BasicStroke(2f);
        g.setClip(left, top, right - left + 1, bottom - top + 1);
        for (Series s : series) {
            List<double[]> pts = s.points().stream().filter(p -> ok(p[0], logX) && ok(p[1], logY))
                    .sorted((a, b) -> Double.compare(a[0], b[0])).toList();
            g.setColor(s.color());
            g.setStroke(s.reference() ? dash(s) : solid);
            Path2D path = new Path2D.Double();
            for (int i = 0; i < pts.size(); i++) {
                double px = map(pts.get(i)[0], xr, logX, left, right);
                double py = map(pts.get(i)[1], yr, logY, bottom, top);
                if (i == 0) {
                    path.moveTo(px, py);
                } else {
                    path.lineTo(px, py);
                }
            }
            g.draw(path);
            if (!s.reference()) {
                for (double[] p : pts) {
                    int px = (int) Math.round(map(p[0], xr, logX, left, right));
                    int py = (int) Math.round(map(p[1], yr, logY, bottom, top));
                    g.fillOval(px - 3, py - 3, 7, 7);
                }
            }
        }
        g.setClip(null);
        g.setStroke(new BasicStroke(1f));
        // legend, top left inside the plot
        int lw = 0;
        for (Series s : series) {
            lw = Math.max(lw, fm.stringWidth(s.name()));
        }
        int lh = series.size() * 17 + 8;
        int lx = left + 8;
        int ly = top + 8;
        g.setColor(new Color(255, 255, 255, 225));
        g.fillRect(lx, ly, lw + 44, lh);
        g.setColor(Color.GRAY);
        g.drawRect(lx, ly, lw + 44, lh);
        for (int i = 0; i < series.size(); i++) {
            Series s = series.get(i);
            int yy = ly + 16 + i * 17;
            g.setColor(s.color());
            g.setStroke(s.reference() ? dash(s) : solid);
            g.drawLine(lx + 6, yy - 4, lx + 32, yy - 4);
            g.setStroke(new BasicStroke(1f));
            g.setColor(Color.BLACK);
            g.drawString(s.name(), lx + 38, yy);
        }
    }

    private static Stroke dash(Series s) {
        return new BasicStroke(1.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, s.dash(), 0f);
    }

    private static boolean ok(double v, boolean log) {
        return Double.isFinite(v) && (!log || v > 0);
    }

    private double[] range(boolean xAxis) {
        boolean log = xAxis ? logX : logY;
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (Series s : series) {
            if (s.reference()) {
                continue; // reference lines must not stretch the axes
            }
            for (double[] p : s.points()) {
                double v = xAxis ? p[0] : p[1];
                if (ok(v, log)) {
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
            }
        }
        if (!Double.isFinite(lo)) {
            lo = 1;
            hi = 10;
        }
        if (log) {
            double a = Math.floor(Math.log10(lo));
            double b = Math.ceil(Math.log10(hi));
            if (b <= a) {
                b = a + 1;
            }
            return new double[] {Math.pow(10, a), Math.pow(10, b)};
        }
        double min = Math.min(0, lo);
        double max = hi <= min ? min + 1 : hi * 1.08;
        double step = niceStep((max - min) / 6);
        return new double[] {Math.floor(min / step) * step, Math.ceil(max / step) * step};
    }

    private static double niceStep(double raw) {
        double e = Math.pow(10, Math.floor(Math.log10(raw)));
        double f = raw / e;
        return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * e;
    }

    /** @return ticks as {value, 1 for major / 0 for minor} */
    private static List<double[]> ticks(double[] r, boolean log) {
        List<double[]> out = new ArrayList<>();
        if (log) {
            for (double d = r[0]; d <= r[1] * 1.0001; d *= 10) {
                out.add(new double[] {d, 1});
                for (int k = 2; k <= 9 && d * k < r[1]; k++) {
                    out.add(new double[] {d * k, 0});
                }
            }
        } else {
            double step = niceStep((r[1] - r[0]) / 6);
            for (double v = r[0]; v <= r[1] + step * 1e-6; v += step) {
                out.add(new double[] {Math.abs(v) < step * 1e-9 ? 0 : v, 1});
            }
        }
        return out;
    }

    private static double map(double v, double[] r, boolean log, double a, double b) {
        double t = log ? (Math.log10(v) - Math.log10(r[0])) / (Math.log10(r[1]) - Math.log10(r[0]))
                : (v - r[0]) / (r[1] - r[0]);
        return a + t * (b - a);
    }

    static String label(double v) {
        if (v == 0) {
            return "0";
        }
        double a = Math.abs(v);
        if (a >= 1e5 || a < 1e-4) {
            return String.format(Locale.ROOT, "1e%d", (int) Math.round(Math.log10(a)));
        }
        String s = String.format(Locale.ROOT, "%.4f", v);
        s = s.replaceAll("0+$", "");
        return s.endsWith(".") ? s.substring(0, s.length() - 1) : s;
    }
}
