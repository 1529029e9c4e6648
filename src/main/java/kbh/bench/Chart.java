package kbh.bench;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Stroke;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.annotations.XYTitleAnnotation;
import org.jfree.chart.block.BlockBorder;
import org.jfree.chart.block.ColumnArrangement;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.title.TextTitle;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.RectangleInsets;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * A line chart of the benchmark figures, drawn by JFreeChart (headless): a title, axes with
 * units, linear or logarithmic, a dot at every measured point, dashed reference lines that
 * do not stretch the axes, and the legend inside the plot at the top left. Panels go side by
 * side into one PNG.
 */
final class Chart {
    /** Colours for the series, distinguishable in print. */
    static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0x9467bd), new Color(0xff7f0e), new Color(0x8c564b), new Color(0xe377c2), new Color(0x17becf)};

    private static final Font BASE = new Font(Font.SANS_SERIF, Font.PLAIN, 13);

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
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        for (int i = 0; i < panels.size(); i++) {
            panels.get(i).chart().draw(g, new Rectangle2D.Double(i * panelWidth, 0, panelWidth, panelHeight));
        }
        g.dispose();
        try (OutputStream out = Files.newOutputStream(file)) {
            ChartUtils.writeBufferedImageAsPNG(out, img);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file, e);
        }
    }

    /** @return this chart as a JFreeChart */
    JFreeChart chart() {
        XYSeriesCollection data = new XYSeriesCollection();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, true);
        Stroke solid = new BasicStroke(2f);
        for (int i = 0; i < series.size(); i++) {
            Series s = series.get(i);
            data.addSeries(points(s, i));
            renderer.setSeriesPaint(i, s.color());
            renderer.setSeriesStroke(i, s.reference()
                    ? new BasicStroke(1.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, s.dash(), 0f) : solid);
            renderer.setSeriesShapesVisible(i, !s.reference());
            renderer.setSeriesShape(i, new Ellipse2D.Double(-3.5, -3.5, 7, 7));
        }
        renderer.setLegendLine(new Line2D.Double(-13, 0, 13, 0));
        double[] xRange = ChartAxes.range(dataPoints(true), logX);
        double[] yRange = ChartAxes.range(dataPoints(false), logY);
        XYPlot plot = new XYPlot(data, ChartAxes.axis(xLabel, logX, xRange, BASE),
                ChartAxes.axis(yLabel, logY, yRange, BASE), renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setOutlinePaint(Color.BLACK);
        plot.setAxisOffset(RectangleInsets.ZERO_INSETS);
        Stroke grid = new BasicStroke(1f);
        plot.setDomainGridlinePaint(new Color(0xE6E6E6));
        plot.setRangeGridlinePaint(new Color(0xE6E6E6));
        plot.setDomainGridlineStroke(grid);
        plot.setRangeGridlineStroke(grid);
        plot.setDomainMinorGridlinesVisible(logX);
        plot.setRangeMinorGridlinesVisible(logY);
        plot.setDomainMinorGridlinePaint(new Color(0xF3F3F3));
        plot.setRangeMinorGridlinePaint(new Color(0xF3F3F3));
        plot.setDomainMinorGridlineStroke(grid);
        plot.setRangeMinorGridlineStroke(grid);
        plot.addAnnotation(legendInside(plot, ChartAxes.valueFraction(0.012, xRange, logX),
                ChartAxes.valueFraction(0.985, yRange, logY)));
        JFreeChart chart = new JFreeChart(null, null, plot, false);
        chart.setTitle(new TextTitle(title, BASE.deriveFont(Font.BOLD, 15f)));
        chart.setBackgroundPaint(Color.WHITE);
        chart.setPadding(new RectangleInsets(10, 8, 8, 16));
        return chart;
    }

    /** The legend in a box at the plot's top left, where the lines of these figures leave room. */
    private static XYTitleAnnotation legendInside(XYPlot plot, double x, double y) {
        LegendTitle legend = new LegendTitle(plot, new ColumnArrangement(), new ColumnArrangement());
        legend.setItemFont(BASE);
        legend.setBackgroundPaint(new Color(255, 255, 255, 225));
        legend.setFrame(new BlockBorder(Color.GRAY));
        legend.setPadding(new RectangleInsets(3, 4, 3, 6));
        XYTitleAnnotation a = new XYTitleAnnotation(x, y, legend, RectangleAnchor.TOP_LEFT);
        a.setMaxWidth(0.95);
        return a;
    }

    /** @return the series' points a log axis can show, in x order */
    private XYSeries points(Series s, int index) {
        // the key must be unique: two series may share a name
        XYSeries xy = new XYSeries(new SeriesKey(index, s.name()), true, true);
        for (double[] p : s.points()) {
            if (ChartAxes.shows(p[0], logX) && ChartAxes.shows(p[1], logY)) {
                xy.add(p[0], p[1]);
            }
        }
        return xy;
    }

    /** @return x (or y) of every measured point: reference lines must not stretch the axes */
    private List<Double> dataPoints(boolean x) {
        List<Double> vs = new ArrayList<>();
        for (Series s : series) {
            if (!s.reference()) {
                s.points().forEach(p -> vs.add(x ? p[0] : p[1]));
            }
        }
        return vs;
    }

    /** A series key that shows its name in the legend. */
    private record SeriesKey(int index, String name) implements Comparable<SeriesKey> {
        @Override
        public int compareTo(SeriesKey o) {
            return Integer.compare(index, o.index);
        }

        @Override
        public String toString() {
            return name;
        }
    }
}
