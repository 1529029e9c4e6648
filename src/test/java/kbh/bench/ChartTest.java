package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.ui.RectangleEdge;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The benchmark charts through JFreeChart, headless: a real PNG, the series drawn where their points are. */
class ChartTest {
    @BeforeAll
    static void headless() {
        System.setProperty("java.awt.headless", "true");
    }

    private static Chart logLog() {
        return new Chart("growth", "persons", "ms", true, true)
                .add("7 objects", List.of(new double[] {17, 0.2}, new double[] {100, 0.3}, new double[] {1000, 0.5}))
                .add("100 objects", List.of(new double[] {17, 2}, new double[] {1000, 8}))
                .reference("n^2", List.of(new double[] {17, 2}, new double[] {1000, 7000}), Color.BLACK,
                        new float[] {2f, 4f});
    }

    @Test
    void twoPanelsGoSideBySideIntoOnePngWithBothSeriesColours(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("growth.png");
        Chart.save(png, 400, 300, List.of(logLog(), new Chart("rules", "rules", "ms", false, false)
                .add("EDB 30", List.of(new double[] {5, 0.03}, new double[] {52, 0.1}))));
        BufferedImage img = ImageIO.read(png.toFile());
        assertNotNull(img, "a PNG ImageIO can read");
        assertEquals(800, img.getWidth());
        assertEquals(300, img.getHeight());
        int first = count(img, 0, 400, Chart.PALETTE[0]);
        int second = count(img, 0, 400, Chart.PALETTE[1]);
        int rightPanel = count(img, 400, 800, Chart.PALETTE[0]);
        assertTrue(first > 50 && second > 50 && rightPanel > 50,
                "series pixels: " + first + ", " + second + ", right panel " + rightPanel);
        assertEquals(0, count(img, 400, 800, Chart.PALETTE[1]), "the right panel has one series");
    }

    @Test
    void aMarkerSitsWhereItsPointIsOnTheLogAxes() {
        JFreeChart chart = logLog().chart();
        ChartRenderingInfo info = new ChartRenderingInfo();
        BufferedImage img = chart.createBufferedImage(620, 500, info);
        Rectangle2D area = info.getPlotInfo().getDataArea();
        XYPlot plot = chart.getXYPlot();
        int x = (int) Math.round(plot.getDomainAxis().valueToJava2D(100, area, RectangleEdge.BOTTOM));
        int y = (int) Math.round(plot.getRangeAxis().valueToJava2D(0.3, area, RectangleEdge.LEFT));
        assertEquals(Chart.PALETTE[0].getRGB(), img.getRGB(x, y), "the 7-objects dot at (100, 0.3)");
        // whole decades, and the n^2 line (up to 7000) does not stretch the y axis beyond the data's 10
        assertEquals(0.1, plot.getRangeAxis().getLowerBound(), 1e-6);
        assertEquals(10, plot.getRangeAxis().getUpperBound(), 1e-6);
        assertEquals(10, plot.getDomainAxis().getLowerBound(), 1e-6);
        assertEquals(1000, plot.getDomainAxis().getUpperBound(), 1e-3);
    }

    @Test
    void axesSpanDecadesOrNiceStepsAndLabelsAreLocaleFree() {
        assertArrayEquals(new double[] {10, 1000}, ChartAxes.range(List.of(17.0, 1000.0), true), 1e-9);
        assertArrayEquals(new double[] {0, 0.06}, ChartAxes.range(List.of(0.01, 0.05), false), 1e-9);
        assertArrayEquals(new double[] {1, 10}, ChartAxes.range(List.of(), true), 1e-9);
        assertEquals("0", ChartAxes.label(0));
        assertEquals("0.005", ChartAxes.label(0.005));
        assertEquals("1000", ChartAxes.label(1000));
        assertEquals("1e5", ChartAxes.label(1e5));
        assertEquals("2.5e-5", ChartAxes.label(2.5e-5));
    }

    private static int count(BufferedImage img, int fromX, int toX, Color c) {
        int n = 0;
        for (int x = fromX; x < toX; x++) {
            for (int y = 0; y < img.getHeight(); y++) {
                n += img.getRGB(x, y) == c.getRGB() ? 1 : 0;
            }
        }
        return n;
    }
}
