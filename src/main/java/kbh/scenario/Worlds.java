package kbh.scenario;

import java.util.ArrayList;
import java.util.List;
import kbh.world.PersonSpec;
import kbh.world.WorldModel;

/** Adds a scenario's walking people to a world. */
final class Worlds {
    private Worlds() {
    }

    static WorldModel withWalkers(WorldModel w, List<PersonSpec> walkers) {
        if (walkers.isEmpty()) {
            return w;
        }
        List<PersonSpec> people = new ArrayList<>(w.people());
        people.addAll(walkers);
        return w.withPeople(people);
    }
}
