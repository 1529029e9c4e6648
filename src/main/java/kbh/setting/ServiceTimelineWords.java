package kbh.setting;

import java.util.Locale;
import kbh.supervisor.Request;
import kbh.supervisor.RequestManager;
import kbh.supervisor.TimelineWords;
import kbh.world.Place;

/** A timeline of services, each with its start and end (the hospital's Table 5.3.4-1). */
final class ServiceTimelineWords implements TimelineWords {
    private final Timelines.Names names;

    ServiceTimelineWords(Timelines.Names names) {
        this.names = names;
    }

    @Override
    public boolean eachService() {
        return true;
    }

    @Override
    public String received(Request r) {
        return "Service request " + r.id() + " of " + names.describeUser(r.requestedBy()) + " received: " + r.service()
                + " for " + r.requestedFor() + " from " + r.from() + " to " + r.to();
    }

    @Override
    public String leg(int leg, Place place, boolean again, String purposes) {
        return "Target location #" + leg + " is " + place.label() + " (" + place.id() + "): " + purposes;
    }

    @Override
    public String arrived(Place place, double localizationError) {
        return null;
    }

    @Override
    public String returning(Place start) {
        return null;
    }

    @Override
    public String backAtStart(Place start, double localizationError, int done, int rescheduled, int broughtBack) {
        return "Robot back at its start point, " + start.label()
                + String.format(Locale.ROOT, " (localized %.2f m from it)", localizationError);
    }

    @Override
    public String report(RequestManager.Entry e) {
        Request r = e.request();
        return "request " + r.id() + " (" + names.describeUser(r.requestedBy()) + ": " + r.service() + " for "
                + r.requestedFor() + ", " + r.from() + " -> " + r.to() + "): "
                + e.status().word().replace('_', ' ') + (e.reason() == null ? "" : " (" + e.reason() + ")");
    }
}
