package kbh.scenario;

/** Parses simulated clock times written hh:mm:ss, mm:ss or seconds (decimals allowed). */
final class Clock {
    /** The latest time a scenario may name: 1,000 hours (a month and more of simulated service). */
    static final long MAX_MILLIS = 1_000L * 3600 * 1000;
    /** Digits only: no sign, no exponent, no NaN or Infinity, which Double.parseDouble would take. */
    private static final java.util.regex.Pattern FORM =
            java.util.regex.Pattern.compile("\\d{1,9}(\\.\\d{1,6})?(:\\d{1,2}(\\.\\d{1,6})?){0,2}");

    private Clock() {
    }

    static long parse(String text, String where) {
        if (!FORM.matcher(text).matches()) {
            throw new ScenarioFileException(where + ": bad time '" + text + "' (write hh:mm:ss, mm:ss or seconds,"
                    + " e.g. 00:01:30 or 90)");
        }
        long millis = parseDigits(text, where);
        if (millis > MAX_MILLIS) {
            throw new ScenarioFileException(where + ": time '" + text + "' is past 1000:00:00, the latest a scenario"
                    + " may name");
        }
        return millis;
    }

    private static long parseDigits(String text, String where) {
        try {
            String[] parts = text.split(":");
            if (parts.length > 3) {
                throw new NumberFormatException();
            }
            double seconds = 0;
            for (int i = 0; i < parts.length; i++) {
                double v = Double.parseDouble(parts[i]);
                if (v < 0 || (i > 0 && v >= 60)) {
                    throw new NumberFormatException(); // minutes and seconds after a colon are 0..59
                }
                seconds = seconds * 60 + v;
            }
            return Math.round(seconds * 1000);
        } catch (NumberFormatException e) {
            throw new ScenarioFileException(where + ": bad time '" + text + "' (write hh:mm:ss, e.g. 00:01:30)");
        }
    }
}
