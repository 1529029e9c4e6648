package kbh.cli;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import kbh.world.Place;
import kbh.world.WorldFileException;
import kbh.world.WorldModel;

/** Shared command-line handling of worlds and places for {@code kbh goto} and {@code kbh world}. */
final class WorldArgs {
    private WorldArgs() {
    }

    /** @return the loaded world, or empty after printing one line saying why not */
    static Optional<WorldModel> load(Path file, PrintWriter err) {
        if (!Files.isRegularFile(file)) {
            err.println("kbh: no world file " + file);
            return Optional.empty();
        }
        try {
            return Optional.of(WorldModel.load(file));
        } catch (WorldFileException e) {
            err.println("kbh: bad world file: " + kbh.util.Printable.of(e.getMessage()));
            return Optional.empty();
        }
    }

    /** A place of the world or a bare point given as "x,y" metres. */
    record Target(String name, double x, double y, Place place) {
    }

    /** @return the place named by name, id or label, or an "x,y" point; empty when neither */
    static Optional<Target> resolve(WorldModel world, String spec) {
        Optional<Place> p = world.findPlace(spec);
        if (p.isPresent()) {
            Place pl = p.get();
            return Optional.of(new Target(pl.describe(), pl.x(), pl.y(), pl));
        }
        double[] xy = point(spec);
        if (xy == null || pointProblem(world, xy) != null) {
            return Optional.empty();
        }
        double x = xy[0];
        double y = xy[1];
        return Optional.of(new Target(String.format(java.util.Locale.ROOT, "(%.2f, %.2f)", x, y), x, y, null));
    }

    /** @return the two numbers of "x,y", or null when it is not two numbers */
    private static double[] point(String spec) {
        String[] xy = spec.split(",");
        if (xy.length != 2) {
            return null;
        }
        try {
            return new double[] {Double.parseDouble(xy[0].trim()), Double.parseDouble(xy[1].trim())};
        } catch (NumberFormatException e) {
            return null;
        }
    }

    /** @return why the robot cannot be sent to a point (not finite, off the map, inside a wall), or null */
    private static String pointProblem(WorldModel world, double[] xy) {
        double[] b = world.bounds();
        if (!(xy[0] >= b[0] && xy[0] <= b[2] && xy[1] >= b[1] && xy[1] <= b[3])) { // NaN too
            return String.format(java.util.Locale.ROOT, "is not inside the world (x from %.1f to %.1f, y from %.1f"
                    + " to %.1f)", b[0], b[2], b[1], b[3]);
        }
        for (kbh.world.Box w : world.walls()) {
            if (w.contains(xy[0], xy[1])) {
                return String.format(java.util.Locale.ROOT, "lies inside a wall or obstacle (the box centred at (%.2f,"
                        + " %.2f)); give a point in free space", w.cx(), w.cy());
            }
        }
        return null;
    }

    static String unknownPlace(WorldModel world, String spec) {
        double[] xy = point(spec);
        if (xy != null) {
            return "kbh: the point '" + spec + "' " + pointProblem(world, xy) + " in " + world.source().getFileName();
        }
        return "kbh: unknown place '" + spec + "' in " + world.source().getFileName()
                + "; known places: " + String.join(", ", world.placeNames()) + " (or x,y in metres)";
    }
}
