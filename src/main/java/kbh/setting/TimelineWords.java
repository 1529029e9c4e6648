package kbh.setting;

import kbh.supervisor.Request;
import kbh.supervisor.RequestManager;
import kbh.world.Place;

/**
 * How the timeline says what the robot does: mechanism, chosen by the setting contract's {@code timeline/1}
 * (services: each service's start and end, the hospital's Table 5.3.4-1; rounds: a round's deliveries, the
 * office's section 5.2.4). The rules a sentence states are the Policy-Base's; these only say what was done.
 */
interface TimelineWords {
    /** @return the words for a contract's timeline/1 answer */
    static TimelineWords of(String style, Names names) {
        return switch (style) {
            case "services" -> new ServiceTimelineWords(names);
            case "rounds" -> new RoundTimelineWords(names);
            default -> throw new kbh.planner.PolicyException("setting_contract:timeline/1 says '" + style
                    + "'; KBH's timelines are services and rounds");
        };
    }

    /** What the words need of the setting: how people and requests are named. */
    interface Names {
        /** @return e.g. "nurse A. Mim" for a user id, or the id */
        String describeUser(String userId);

        /** @return the request's label from the contract (the office's object kind), or null */
        String label(long requestId);

        /** @return the start point's name */
        String start();
    }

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
