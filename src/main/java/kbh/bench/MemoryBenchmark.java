package kbh.bench;

import java.nio.file.Path;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import java.util.TreeMap;
import kbh.memory.Experience;
import kbh.memory.LongTermMemory;
import kbh.memory.MemoryManager;
import kbh.memory.Recall;
import kbh.sim.SimWorld;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The Memory Manager's benchmark ({@code kbh bench memory}): how far the ETAs are off after the robot learned from
 * 1, 5 and 20 earlier runs, beside the straight-line estimate; and what recall before planning costs with 10,000
 * experiences stored.
 */
public final class MemoryBenchmark {
    private MemoryBenchmark() {
    }

    /**
     * The legs one run drove, in order, and the requests they served: what an ETA is checked against.
     *
     * @param legs every leg of the run once, by start time
     * @param lastLeg for each request, the index in {@code legs} of the leg that ended its service
     */
    public record DrivenRun(List<Experience.Leg> legs, Map<Long, Integer> lastLeg) {
        /** @return the run's experiences turned into its legs in order (a leg several requests shared, once) */
        public static DrivenRun of(List<Experience> experiences) {
            TreeMap<Long, Experience.Leg> byStart = new TreeMap<>();
            for (Experience e : experiences) {
                e.legs().forEach(l -> byStart.putIfAbsent(l.simStartMs(), l));
            }
            List<Experience.Leg> legs = new ArrayList<>(byStart.values());
            Map<Long, Integer> last = new TreeMap<>();
            for (Experience e : experiences) {
                e.legs().stream().max(Comparator.comparingLong(Experience.Leg::simEndMs))
                        .ifPresent(l -> last.put(e.requestId(), legs.indexOf(byStart.get(l.simStartMs()))));
            }
            return new DrivenRun(legs, last);
        }
    }

    /** How one estimate of a leg's duration is made. */
    public interface LegEstimate {
        double seconds(Experience.Leg leg);
    }

    /** @return the straight-line estimate: the leg's ends apart, at the robot's top speed */
    public static LegEstimate straightLine(WorldModel world) {
        return l -> {
            Place a = l.from() == null ? null : world.findPlace(l.from()).orElse(null);
            Place b = world.findPlace(l.to()).orElse(null);
            return a == null || b == null ? 0 : Math.hypot(a.x() - b.x(), a.y() - b.y()) / SimWorld.MAX_SPEED;
        };
    }

    /** @return the learned estimate: the mean of the leg's learned durations, the straight line when none */
    public static LegEstimate learned(List<Recall.LegDuration> durations, LegEstimate otherwise) {
        Map<String, Double> mean = new TreeMap<>();
        durations.forEach(d -> mean.put(d.from() + "\u0000" + d.to(), d.meanSeconds()));
        return l -> {
            Double m = mean.get(l.from() + "\u0000" + l.to());
            return m != null ? m : otherwise.seconds(l);
        };
    }

    /**
     * The absolute ETA errors of a run, made when its first leg began: each request's ETA is the start plus the
     * estimated durations of the legs up to the one that ended its service; the error is how far that is from when
     * it did end.
     *
     * @return one error per request, in seconds
     */
    public static List<Double> etaErrors(DrivenRun run, LegEstimate estimate) {
        List<Double> out = new ArrayList<>();
        if (run.legs().isEmpty()) {
            return out;
        }
        double[] eta = new double[run.legs().size()];
        double t = run.legs().get(0).simStartMs() / 1000.0;
        for (int i = 0; i < eta.length; i++) {
            t += estimate.seconds(run.legs().get(i));
            eta[i] = t;
        }
        run.lastLeg().forEach((id, i) -> out.add(Math.abs(eta[i] - run.legs().get(i).simEndMs() / 1000.0)));
        return out;
    }

    /** @return the mean of the values */
    public static double mean(List<Double> xs) {
        return xs.stream().mapToDouble(Double::doubleValue).average().orElse(Double.NaN);
    }

    /**
     * Fills a memory file with synthetic experiences between the world's places (two legs and a hand-over each),
     * in one shift per 100, so that recall has that many to look through.
     */
    public static void fill(Path file, WorldModel world, int experiences, long seed) {
        List<Place> places = world.places();
        Random rnd = new Random(seed);
        LocalDate today = LocalDate.now();
        try (LongTermMemory ltm = LongTermMemory.open(file)) {
            for (int i = 0; i < experiences; i++) {
                Place a = places.get(rnd.nextInt(places.size()));
                Place b = places.get(rnd.nextInt(places.size()));
                Place c = places.get(rnd.nextInt(places.size()));
                long t0 = rnd.nextInt(3_600_000);
                long t1 = t0 + 5_000 + rnd.nextInt(60_000);
                long t2 = t1 + 5_000 + rnd.nextInt(60_000);
                String person = "p" + (1 + rnd.nextInt(50));
                ltm.archive(new Experience(1 + i / 100, i + 1, "deliverObject", "n01", person, "completed", null, t0,
                        t2, List.of(new Experience.Leg(a.name(), b.name(), 20, 20, t0, t1, "arrived"),
                        new Experience.Leg(b.name(), c.name(), 20, 20, t1, t2, "arrived")),
                        List.of(new Experience.HandOver(person, rnd.nextDouble() < 0.8, t2)), List.of(), List.of(),
                        List.of()), today);
            }
        }
    }

    /**
     * Times recall before planning once: what {@link MemoryManager#beforePlanning} reads (every leg duration,
     * absence rate and receivers' recent hand-overs), and one learned leg for an ETA.
     *
     * @return nanoseconds
     */
    public static long recallOnce(MemoryManager memory, String from, String to) {
        long t0 = System.nanoTime();
        memory.stm().legDurations();
        memory.stm().absenceRates();
        memory.stm().recentHandOvers(MemoryManager.RECENT_HAND_OVERS);
        memory.stm().legDuration(from, to);
        return System.nanoTime() - t0;
    }

    /** @return "12.3" */
    public static String seconds(double s) {
        return String.format(Locale.ROOT, "%.1f", s);
    }
}
