package kbh.scenario;

import java.util.ArrayList;
import java.util.List;
import kbh.world.PersonSpec;

/** Parses a scenario's walking person: {@code person NAME speed V [loop 0|1] [start T] route x,y x,y ...}. */
final class Walkers {
    private Walkers() {
    }

    static PersonSpec parse(List<String> w, String where) {
        if (w.size() < 2) {
            throw new ScenarioFileException(where + ": write 'person NAME speed V route x,y x,y ...'");
        }
        String name = w.get(1);
        double speed = 0.6;
        boolean loop = true;
        double start = 0;
        List<double[]> route = new ArrayList<>();
        for (int i = 2; i < w.size(); i++) {
            String k = w.get(i);
            try {
                switch (k) {
                    case "speed" -> speed = Double.parseDouble(w.get(++i));
                    case "loop" -> loop = !w.get(++i).equals("0");
                    case "start" -> start = Clock.parse(w.get(++i), where) / 1000.0;
                    case "route" -> {
                        while (i + 1 < w.size() && w.get(i + 1).contains(",")) {
                            String[] xy = w.get(++i).split(",");
                            route.add(new double[] {Double.parseDouble(xy[0]), Double.parseDouble(xy[1])});
                        }
                    }
                    default -> throw new ScenarioFileException(where + ": unknown person setting '" + k
                            + "' (speed, loop, start, route)");
                }
            } catch (NumberFormatException | IndexOutOfBoundsException e) {
                throw new ScenarioFileException(where + ": bad value for person setting '" + k + "'");
            }
        }
        if (speed <= 0) {
            throw new ScenarioFileException(where + ": person " + name + " needs a positive speed (m/s), not " + speed);
        }
        if (route.size() < 2) {
            throw new ScenarioFileException(where + ": person " + name + " needs a route of two or more x,y points");
        }
        try {
            return new PersonSpec(name, speed, route, loop, start, 0.25);
        } catch (IllegalArgumentException e) {
            throw new ScenarioFileException(where + ": " + e.getMessage());
        }
    }
}
