package kbh.memory;

import java.util.List;

/**
 * One service experience, the thesis's "case structure" (section 4.2, Fig. 4.2-3 steps 16-17): who asked for
 * which service for whom, each leg the robot drove for it, each hand-over attempt, the brakes, cancellations and
 * re-plans while it was open, and how it ended. Times are simulated milliseconds of the shift that made it.
 *
 * @param shift which run of the robot on this memory made it, from 1
 * @param outcome completed, failed, cancelled, or outstanding (the shift ended first)
 * @param reason why it failed, or who cancelled it; null otherwise
 * @param simStartMs when the request was accepted
 * @param simEndMs when it ended
 */
public record Experience(int shift, long requestId, String service, String requestedBy, String requestedFor,
        String outcome, String reason, long simStartMs, long simEndMs, List<Leg> legs, List<HandOver> handOvers,
        List<Note> brakes, List<Note> cancellations, List<Note> replans) {
    public Experience {
        legs = List.copyOf(legs);
        handOvers = List.copyOf(handOvers);
        brakes = List.copyOf(brakes);
        cancellations = List.copyOf(cancellations);
        replans = List.copyOf(replans);
    }

    /**
     * One change of location driven for the service.
     *
     * @param from the named place the robot set off from, or null (it stood between places)
     * @param plannedMetres the planned path's length when it set off, or NaN when no path was found
     * @param drivenMetres the length actually driven
     * @param outcome arrived, blocked, unreachable or aborted
     */
    public record Leg(String from, String to, double plannedMetres, double drivenMetres, long simStartMs,
            long simEndMs, String outcome) {
        /** @return the simulated seconds the leg took */
        public double seconds() {
            return (simEndMs - simStartMs) / 1000.0;
        }

        /** @return true when the robot reached the place */
        public boolean arrived() {
            return "arrived".equals(outcome);
        }
    }

    /**
     * One attempt to hand something over, or to meet someone.
     *
     * @param present true when the receiver could take it
     */
    public record HandOver(String receiver, boolean present, long simMs) {
        /** @return the hour of the simulated clock, 0 to 23 */
        public int hourOfDay() {
            return (int) (simMs / 3_600_000L % 24);
        }
    }

    /**
     * A brake, a cancellation or a re-plan while the service was open.
     *
     * @param text the brake's reason, who cancelled, or why the plan was made again
     */
    public record Note(long simMs, String text) {
    }
}
