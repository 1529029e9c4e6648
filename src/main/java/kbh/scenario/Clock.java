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
            for (String p : parts) {
                double v = Double.parseDouble(p);
                if (v < 0) {
                    throw new NumberFormatException();
                }
                seconds = seconds * 60 + v;
            }
            return Math.round(seconds * 1000);
        } catch (NumberFormatException e) {
            throw new ScenarioFileException(where + ": bad time '" + text + "' (write hh:mm:ss, e.g. 00:01:30)");
        }
    }
}
