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
            err.println("kbh: bad world file: " + e.getMessage());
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
        String[] xy = spec.split(",");
        if (xy.length == 2) {
            try {
                double x = Double.parseDouble(xy[0].trim());
                double y = Double.parseDouble(xy[1].trim());
                return Optional.of(new Target(String.format(java.util.Locale.ROOT, "(%.2f, %.2f)", x, y), x, y, null));
            } catch (NumberFormatException e) {
                return Optional.empty();
            }
        }
        return Optional.empty();
    }

    static String unknownPlace(WorldModel world, String spec) {
        return "kbh: unknown place '" + spec + "' in " + world.source().getFileName()
                + "; known places: " + String.join(", ", world.placeNames()) + " (or x,y in metres)";
    }
}
