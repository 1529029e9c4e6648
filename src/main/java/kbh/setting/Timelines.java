package kbh.setting;

import kbh.supervisor.TimelineWords;

/** The timeline's words of a setting, as its contract's timeline/1 names them, and what they need of it. */
final class Timelines {
    private Timelines() {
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

    /** @return the words for a contract's timeline/1 answer */
    static TimelineWords of(String style, Names names) {
        return switch (style) {
            case "services" -> new ServiceTimelineWords(names);
            case "rounds" -> new RoundTimelineWords(names);
            default -> throw new kbh.planner.PolicyException("setting_contract:timeline/1 says '" + style
                    + "'; KBH's timelines are services and rounds");
        };
    }
}
