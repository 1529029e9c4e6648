package kbh.bench;

import java.awt.Color;
import java.awt.Font;
import java.text.FieldPosition;
import java.text.NumberFormat;
import java.text.ParsePosition;
import java.util.List;
import java.util.Locale;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.ui.RectangleInsets;

/**
 * The axes of the benchmark charts: a log axis spans whole decades, labelled at each power of
 * ten, with a faint grid line at 2..9 times it (JFreeChart 1.5.6 draws no minor tick mark on a
 * log axis: ValueAxis skips the mark of a tick without a label); a linear axis starts at 0 (or below, for negative values)
 * and steps by 1, 2 or 5 times a power of ten, about six steps.
 */
final class ChartAxes {
    private ChartAxes() {
    }

    /** @return whether an axis can show v (a log axis nothing at or below 0) */
    static boolean shows(double v, boolean log) {
        return Double.isFinite(v) && (!log || v > 0);
    }

    /** @return the axis's {low, high} for these values; 1 to 10 when there are none */
    static double[] range(List<Double> values, boolean log) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (double v : values) {
            if (shows(v, log)) {
                lo = Math.min(lo, v);
                hi = Math.max(hi, v);
            }
        }
        if (!Double.isFinite(lo)) {
            lo = 1;
            hi = 10;
        }
        if (log) {
            double a = Math.floor(Math.log10(lo));
            double b = Math.max(a + 1, Math.ceil(Math.log10(hi)));
            return new double[] {Math.pow(10, a), Math.pow(10, b)};
        }
        double min = Math.min(0, lo);
        double max = hi <= min ? min + 1 : hi * 1.08;
        double step = step(min, max);
        return new double[] {Math.floor(min / step) * step, Math.ceil(max / step) * step};
    }

    /** @return a JFreeChart axis over range, ticks labelled as {@link #label} */
    static ValueAxis axis(String label, boolean log, double[] range, Font font) {
        ValueAxis axis;
        if (log) {
            LogAxis a = new LogAxis(label);
            a.setBase(10);
            a.setSmallestValue(range[0]);
            // one major tick a decade; 9 minor steps of a tenth of the next power: 2, 3, ... 9 times this one
            a.setTickUnit(new NumberTickUnit(1, LABELS, 9));
            a.setNumberFormatOverride(LABELS);
            axis = a;
        } else {
            NumberAxis a = new NumberAxis(label);
            a.setTickUnit(new NumberTickUnit(step(range[0], range[1]), LABELS));
            axis = a;
        }
        if (log) {
            // LogAxis rounds log10 of its bounds and then loses the ticks at both ends (log10(0.1) is
            // -0.9999999999999998): widen the range by a hair so 0.1 and 1000 keep their labels
            axis.setRange(range[0] * (1 - 1e-9), range[1] * (1 + 1e-9));
        } else {
            axis.setRange(range[0], range[1]);
        }
        axis.setLabelFont(font);
        axis.setTickLabelFont(font);
        axis.setTickMarkPaint(Color.BLACK);
        axis.setTickMarkOutsideLength(6);
        axis.setTickLabelInsets(new RectangleInsets(9, 9, 2, 2)); // clear of the tick marks (below and left)
        return axis;
    }

    /**
     * @param fraction of the axis's length, as drawn (on a log axis, of its decades)
     * @return the same place as a fraction of the axis's values: what JFreeChart's
     *         XYTitleAnnotation takes (it interpolates relative places linearly in value, also
     *         on a log axis, which would push a legend at 1 % of a log axis to a sixth of it)
     */
    static double valueFraction(double fraction, double[] range, boolean log) {
        if (!log) {
            return fraction;
        }
        double v = range[0] * Math.pow(range[1] / range[0], fraction);
        return (v - range[0]) / (range[1] - range[0]);
    }

    private static double step(double min, double max) {
        double raw = (max - min) / 6;
        double e = Math.pow(10, Math.floor(Math.log10(raw)));
        double f = raw / e;
        return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * e;
    }

    /** @return a tick label: 0, 0.005, 250, 1e5, 2.5e-5 (no locale's grouping or decimal comma) */
    static String label(double v) {
        double a = Math.abs(v);
        if (a < 1e-12) {
            return "0"; // a tick at 0 computed as a sum of steps can miss it by a rounding error
        }
        if (a >= 1e5 || a < 1e-4) {
            int exponent = (int) Math.floor(Math.log10(a) + 1e-9);
            return decimals(v / Math.pow(10, exponent), 3) + "e" + exponent;
        }
        return decimals(v, 4);
    }

    /** @return v with at most n decimals, trailing zeros dropped */
    private static String decimals(double v, int n) {
        String s = String.format(Locale.ROOT, "%." + n + "f", v).replaceAll("0+$", "");
        return s.endsWith(".") ? s.substring(0, s.length() - 1) : s;
    }

    /** {@link #label} as the NumberFormat JFreeChart's axes ask for. */
    private static final NumberFormat LABELS = new NumberFormat() {
        @Override
        public StringBuffer format(double number, StringBuffer to, FieldPosition pos) {
            return to.append(label(number));
        }

        @Override
        public StringBuffer format(long number, StringBuffer to, FieldPosition pos) {
            return to.append(label(number));
        }

        @Override
        public Number parse(String source, ParsePosition pos) {
            throw new UnsupportedOperationException("tick labels are only written");
        }
    };
}
