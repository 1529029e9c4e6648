package kbh.memory;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import kbh.world.Place;

/**
 * The Executive Planner's estimated times of arrival (issue 13): each leg takes the mean of its learned durations,
 * or, when the robot never drove it, its straight-line length at the robot's top speed.
 */
public final class EtaEstimator {
    /**
     * One stop of the plan.
     *
     * @param place the world's place name
     * @param requestIds the requests served there
     */
    public record Stop(String place, List<Long> requestIds) {
    }

    /**
     * Where the robot is when the estimate is made.
     *
     * @param from the named place it last stood at (or is driving from)
     * @param simMs now
     * @param legStartMs when the leg under way began, or -1 when the robot stands at {@code from}
     */
    public record Position(String from, long simMs, long legStartMs) {
    }

    private final ShortTermMemory stm;
    private final Function<String, Place> places;
    private final double speed;

    /**
     * @param places the world's places by name (null for none)
     * @param speed the robot's top speed, m/s
     */
    public EtaEstimator(ShortTermMemory stm, Function<String, Place> places, double speed) {
        this.stm = stm;
        this.places = places;
        this.speed = speed;
    }

    /**
     * @param stops the visits still to make, in order; the first is the one being driven to when a leg is under way
     * @return each request's ETA (its last stop), in plan order
     */
    public Map<Long, Eta> estimate(Position at, List<Stop> stops) {
        Map<Long, Eta> out = new LinkedHashMap<>();
        // Every learned leg in one question of the memory, not one a stop: a panel asks for 2,000 stops.
        Map<String, Recall.LegDuration> learnedLegs = new java.util.HashMap<>();
        for (Recall.LegDuration d : stm.legDurations()) {
            learnedLegs.put(d.from() + '\n' + d.to(), d);
        }
        double t = at.simMs();
        String from = at.from();
        int legs = 0;
        int learned = 0;
        int experiences = 0;
        for (int i = 0; i < stops.size(); i++) {
            Stop s = stops.get(i);
            // Every visit is a leg, even to the place the robot is named after (the hospital robot starts in
            // front of the Nurses Room, and that first leg takes it ten seconds).
            Recall.LegDuration d = from == null ? null : learnedLegs.get(from + '\n' + s.place());
                double seconds = d != null ? d.meanSeconds() : straightLine(from, s.place());
                if (i == 0 && at.legStartMs() >= 0) {
                    seconds = Math.max(0, seconds - (at.simMs() - at.legStartMs()) / 1000.0); // part of it is driven
                }
                t += seconds * 1000;
                legs++;
            if (d != null) {
                learned++;
                experiences += d.count();
            }
            from = s.place();
            for (long id : s.requestIds()) {
                out.remove(id); // keyed again so that the order is that of each request's last stop
                out.put(id, new Eta(Math.round(t), learned, legs, experiences));
            }
        }
        return out;
    }

    /** The learned legs, read once per estimator when a leg's time is asked alone. */
    private Map<String, Recall.LegDuration> learned;

    /** @return how long the leg takes: the mean of its learned durations, else the straight line, seconds */
    public double legSeconds(String from, String to) {
        if (learned == null) {
            learned = new java.util.HashMap<>();
            for (Recall.LegDuration d : stm.legDurations()) {
                learned.put(d.from() + '\n' + d.to(), d);
            }
        }
        Recall.LegDuration d = learned.get(from + '\n' + to);
        return d != null ? d.meanSeconds() : straightLine(from, to);
    }

    /** @return the straight-line estimate of a leg's duration, seconds (0 when a place is unknown) */
    public double straightLine(String from, String to) {
        Place a = from == null ? null : places.apply(from);
        Place b = places.apply(to);
        if (a == null || b == null) {
            return 0;
        }
        return Math.hypot(a.x() - b.x(), a.y() - b.y()) / speed;
    }
}
