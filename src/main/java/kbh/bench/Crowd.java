package kbh.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import kbh.world.PersonSpec;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * A crowd for {@code kbh bench sim}: people walking to and fro along the world's corridors (between two
 * corridor points, each on a lane of its own across the corridor), from a fixed seed, so every run meets
 * the same crowd. Straight lines between corridor points stay in the corridor; lines between rooms would
 * push people into walls.
 */
final class Crowd {
    private static final double LANE = 0.8; // metres either side of the corridor points' line

    private Crowd() {
    }

    /** @return the world with n more walking people; the world's own people stay */
    static WorldModel of(WorldModel world, int n, long seed) {
        List<Place> corridor = world.places().stream().filter(p -> p.name().toLowerCase().contains("corridor"))
                .toList();
        List<Place> ends = corridor.size() >= 2 ? corridor : world.places();
        if (n == 0 || ends.size() < 2) {
            return world;
        }
        Random rnd = new Random(seed);
        List<PersonSpec> people = new ArrayList<>(world.people());
        for (int i = 0; i < n; i++) {
            Place a = ends.get(rnd.nextInt(ends.size()));
            Place b = ends.get(rnd.nextInt(ends.size()));
            while (b.equals(a)) {
                b = ends.get(rnd.nextInt(ends.size()));
            }
            double lane = (rnd.nextDouble() * 2 - 1) * LANE;
            double dx = b.x() - a.x();
            double dy = b.y() - a.y();
            double len = Math.hypot(dx, dy);
            // The lane is off the line between the two points, across it.
            double ox = -dy / len * lane;
            double oy = dx / len * lane;
            List<double[]> route = List.of(new double[] {a.x() + ox, a.y() + oy}, new double[] {b.x() + ox, b.y() + oy});
            people.add(new PersonSpec("walker" + (i + 1), 0.4 + rnd.nextDouble() * 0.8, route, true,
                    rnd.nextDouble() * 60, 0.25));
        }
        return world.withPeople(people);
    }
}
