package kbh.memory;

/**
 * An estimated time of arrival: when the robot will have done a request's last visit of the plan.
 *
 * @param simMs the simulated time it is expected at
 * @param learnedLegs how many of the legs up to it have a learned duration
 * @param legs how many legs up to it there are
 * @param experiences how many driven legs the learned durations come from
 */
public record Eta(long simMs, int learnedLegs, int legs, int experiences) {
    /** @return "from experience: 7 legs driven before", "straight-line estimate", or a mix, said to people */
    public String source() {
        if (learnedLegs == 0) {
            return "straight-line estimate";
        }
        String driven = experiences + " leg" + (experiences == 1 ? "" : "s") + " driven before";
        return learnedLegs == legs ? "from experience: " + driven
                : "from experience for " + learnedLegs + " of " + legs + " legs (" + driven + "), straight line for the rest";
    }

    /** @return true when every leg up to it has a learned duration */
    public boolean fromExperience() {
        return legs > 0 && learnedLegs == legs;
    }
}
