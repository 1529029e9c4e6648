package kbh.memory;

/** What the memory answers before planning (Fig. 4.2-3, steps 6-9): plain records, learned from experiences. */
public final class Recall {
    private Recall() {
    }

    /**
     * The learned duration of one leg.
     *
     * @param meanSeconds the mean simulated seconds of the legs the robot drove to the end
     * @param count how many legs it learned from
     */
    public record LegDuration(String from, String to, double meanSeconds, int count) {
    }

    /**
     * How often a receiver was absent at an hour of the simulated day.
     *
     * @param rate absent attempts / attempts, 0 to 1
     * @param count attempts
     */
    public record AbsenceRate(String person, int hourOfDay, double rate, int count) {
    }

    /**
     * One of a receiver's last hand-over attempts.
     *
     * @param ago 1 for the most recent, 2 for the one before, ...
     */
    public record RecentHandOver(String person, int ago, boolean present) {
    }
}
