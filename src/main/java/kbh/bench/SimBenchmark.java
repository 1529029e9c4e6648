package kbh.bench;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import kbh.controller.Controller;
import kbh.sim.SimMethod;
import kbh.sim.SimWorld;
import kbh.controller.NavOutcome;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * Measures how much faster than real time the simulator (our Player/Stage) runs while the
 * Controller drives the robot on a tour of every place; for {@code kbh bench sim}.
 */
public final class SimBenchmark {
    /** One measurement: simulated and wall-clock seconds, and their ratio. */
    public record Result(String world, boolean laser, double simSeconds, double wallSeconds) {
        public double realTimeFactor() {
            return simSeconds / wallSeconds;
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%s laser %s: %.0f s simulated in %.3f s -> %.0fx real time",
                    world, laser ? "on " : "off", simSeconds, wallSeconds, realTimeFactor());
        }
    }

    private SimBenchmark() {
    }

    /**
     * Drives a tour of the world's places (start to each place in file order, again and again)
     * for {@code simSeconds} of simulated time and times the stepping, planning included.
     */
    public static Result run(WorldModel world, double simSeconds, boolean laser) {
        return run(world, simSeconds, laser, SimMethod.FEW_BODIES);
    }

    /** The same tour with the floor's walkers and laser computed by {@code method} (the same run, another cost). */
    public static Result run(WorldModel world, double simSeconds, boolean laser, SimMethod method) {
        SimWorld sim = new SimWorld(world, laser, method);
        Controller controller = new Controller(sim);
        controller.addStepObserver(s -> {
            if (s.time() >= simSeconds) {
                controller.abort();
            }
        });
        List<Place> places = world.places();
        long t0 = System.nanoTime();
        int i = 0;
        double lapStart = sim.time();
        while (sim.time() < simSeconds) {
            if (!places.isEmpty() && controller.goTo(places.get(i++ % places.size())).outcome() == NavOutcome.ABORTED) {
                break;
            }
            if (places.isEmpty() || i % places.size() == 0) {
                if (sim.time() == lapStart) {
                    // nowhere to drive (no places, or none reachable): let the world run with the robot standing
                    controller.idle(simSeconds - sim.time());
                }
                lapStart = sim.time();
            }
        }
        double wall = (System.nanoTime() - t0) / 1e9;
        return new Result(world.source().getFileName().toString(), laser, sim.time(), wall);
    }

    /** @return the world with n more people walking its corridors, the same crowd for the same n */
    public static WorldModel crowded(WorldModel world, int n) {
        return Crowd.of(world, n, 20261215L + n);
    }

    /** @return the real-time factor; a short warm-up run first lets the JIT compile the hot paths */
    public static double realTimeFactor(WorldModel world, double simSeconds, boolean laser) {
        run(world, Math.min(60, simSeconds), laser);
        return run(world, simSeconds, laser).realTimeFactor();
    }

    /** {@code java kbh.sim.SimBenchmark [world-file [sim-seconds]]}. */
    public static void main(String[] args) {
        Path file = Path.of(args.length > 0 ? args[0] : "worlds/hospital.world");
        double seconds = args.length > 1 ? Double.parseDouble(args[1]) : 1800;
        WorldModel world = WorldModel.load(file);
        for (boolean laser : new boolean[] {true, false}) {
            run(world, 120, laser);
            System.out.println(run(world, seconds, laser));
        }
    }
}
