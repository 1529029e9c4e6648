package kbh.scenario;

/** Parses simulated clock times written hh:mm:ss, mm:ss or seconds (decimals allowed). */
final class Clock {
    private Clock() {
    }

    static long parse(String text, String where) {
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
