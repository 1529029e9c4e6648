package kbh.setting;

import java.util.Locale;
import kbh.supervisor.Request;
import kbh.supervisor.RequestManager;
import kbh.supervisor.TimelineWords;
import kbh.world.Place;

/** A timeline of rounds: where the robot goes, what it delivered, what it brings back (the office's 5.2.4). */
final class RoundTimelineWords implements TimelineWords {
    private final Timelines.Names names;

    RoundTimelineWords(Timelines.Names names) {
        this.names = names;
    }

    @Override
    public boolean eachService() {
        return false;
    }

    @Override
    public String received(Request r) {
        return null; // the scenario and the console say what the secretary entered
    }

    @Override
    public String leg(int leg, Place place, boolean again, String purposes) {
        return (again ? "Going back to " : "Going to ") + place.label();
    }

    @Override
    public String arrived(Place place, double localizationError) {
        return String.format(Locale.ROOT, "Arrived at %s, localized %.2f m from it", place.label(), localizationError);
    }

    @Override
    public String returning(Place start) {
        return "Returning to the service start point " + start.name();
    }

    @Override
    public String backAtStart(Place start, double localizationError, int done, int rescheduled, int broughtBack) {
        return "Robot back at " + names.start() + "; reporting: " + done + " delivered"
                + (rescheduled == 0 ? "" : ", " + rescheduled + " re-scheduled")
                + (broughtBack == 0 ? "" : ", " + broughtBack + " withdrawn and brought back");
    }

    @Override
    public String report(RequestManager.Entry e) {
        Request r = e.request();
        String label = names.label(r.id());
        String head = "object " + r.id() + " (" + (r.item() == null ? r.service() : r.item().category()) + " for "
                + r.requestedFor() + ", " + (label == null ? "unplanned" : label) + "): ";
        return head + switch (e.status()) {
            case COMPLETED -> "delivered" + (e.reason() == null ? "" : " " + e.reason());
            case FAILED -> "NOT delivered, " + e.reason();
            case ACCEPTED, SCHEDULED, IN_SERVICE -> e.reason() == null ? "waiting for a round" : e.reason();
            default -> e.status().word() + (e.reason() == null ? "" : " (" + e.reason() + ")");
        };
    }
}
