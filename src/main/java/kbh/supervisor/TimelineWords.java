package kbh.supervisor;

import kbh.world.Place;

/**
 * How the timeline says what the robot does: mechanism, one of two styles the setting contract's timeline/1 names
 * (services: each service's start and end, the hospital's Table 5.3.4-1; rounds: a round's deliveries, the office's
 * section 5.2.4). The rules a sentence states are the Policy-Base's; these only say what was done.
 */
public interface TimelineWords {
    /** @return true when the timeline says each service's start and end */
    boolean eachService();

    /** @return the timeline's line when a request was accepted, or null for none */
    String received(Request r);

    /** @return the timeline's line for a leg */
    String leg(int leg, Place place, boolean again, String purposes);

    /** @return the timeline's line on arriving, or null for none */
    String arrived(Place place, double localizationError);

    /** @return the timeline's line when the robot sets off home, or null for none */
    String returning(Place start);

    /** @return the timeline's line when the robot is back at its start */
    String backAtStart(Place start, double localizationError, int done, int rescheduled, int broughtBack);

    /** @return one line of the final report on a request */
    String report(RequestManager.Entry e);
}
