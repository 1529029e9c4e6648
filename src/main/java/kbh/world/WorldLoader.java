package kbh.world;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** Turns a parsed Stage world file into a {@link WorldModel} (floor plans, walls, places, robot, people). */
final class WorldLoader {
    private static final Logger LOG = LoggerFactory.getLogger(WorldLoader.class);
    /** Stage's pioneer2dx footprint in metres. */
    private static final double PIONEER_LENGTH = 0.44;
    private static final double PIONEER_WIDTH = 0.38;
    private static final double BOUNDARY_THICKNESS = 0.05;

    private static final Set<String> FLOORPLAN_KEYS = Set.of("name", "size", "pose", "bitmap", "boundary", "obstacle_return");
    private static final Set<String> WALL_KEYS = Set.of("name", "size", "pose", "obstacle_return");
    private static final Set<String> ROBOT_KEYS = Set.of("name", "pose", "size");
    private static final Set<String> PLACE_KEYS = Set.of("name", "id", "label", "pose");
    private static final Set<String> PERSON_KEYS = Set.of("name", "speed", "route", "loop", "start_time", "pose", "radius");

    private final List<Box> walls = new ArrayList<>();
    private final List<Place> places = new ArrayList<>();
    /** Where each place was defined, for messages. */
    private final java.util.Map<String, String> placeWhere = new java.util.HashMap<>();
    private final List<PersonSpec> people = new ArrayList<>();
    private final Set<String> ignored = new TreeSet<>();
    private final List<RobotStart> robots = new ArrayList<>();
    private Path file;

    private WorldLoader() {
    }

    static WorldModel load(Path path) {
        WorldFileParser.Parsed parsed = WorldFileParser.parse(path);
        WorldLoader l = new WorldLoader();
        l.file = parsed.file();
        l.ignored.addAll(parsed.globals().keySet());
        for (WorldEntity e : parsed.entities()) {
            l.entity(e, 0, 0, 0);
        }
        if (l.robots.isEmpty()) {
            throw new WorldFileException(parsed.file().getFileName() + ":1",
                    "no robot: add a pioneer2dx or position entity with a pose");
        }
        l.checkSpan();
        l.checkPlacesAreFree();
        if (!l.ignored.isEmpty()) {
            // One line per load: Stage files are full of GUI and plugin settings we do not simulate. Only names
            // that look like settings are shown: an include of some other file must not echo its contents.
            List<String> shown = l.ignored.stream().filter(kbh.util.Printable::isSettingName).toList();
            long others = l.ignored.size() - shown.size();
            LOG.warn("{}: ignored {} Stage settings that KBH does not simulate: {}{}",
                    parsed.file().getFileName(), l.ignored.size(), String.join(", ", shown),
                    others == 0 ? "" : (shown.isEmpty() ? "" : ", and ") + others + " that are not setting names"
                            + " (is an include a world file?)");
        }
        return new WorldModel(parsed.file(), l.walls, l.places, l.robots, l.people, l.ignored);
    }

    /** @param px, py, pyaw the parent's pose: Stage child poses are relative to their parent */
    private void entity(WorldEntity e, double px, double py, double pyaw) {
        if (e.isA("place")) {
            place(e, px, py, pyaw);
        } else if (e.isA("person")) {
            person(e);
        } else if (e.isA("position")) {
            robot(e, px, py, pyaw);
        } else if (e.isA("floorplan") || e.has("bitmap")) {
            floorplan(e, px, py, pyaw);
        } else if (e.isA("model")) {
            wall(e, px, py, pyaw);
        } else {
            ignored.add(e.type());
        }
    }

    /** A place the robot could never reach is a mistake in the file: say where, rather than drive at it. */
    private void checkPlacesAreFree() {
        for (Place p : places) {
            for (Box w : walls) {
                if (w.contains(p.x(), p.y())) {
                    throw new WorldFileException(placeWhere.get(p.name().toLowerCase(java.util.Locale.ROOT)),
                            String.format(java.util.Locale.ROOT, "place %s at (%.2f, %.2f) lies inside a wall or obstacle"
                                    + " (the box centred at (%.2f, %.2f)); move it into free space", p.name(), p.x(), p.y(),
                                    w.cx(), w.cy()));
                }
            }
        }
    }

    private double[] pose(WorldEntity e, double px, double py, double pyaw) {
        e.get("pose").ifPresent(v -> {
            if (v.asTuple(2).length == 3) {
                // Stage 2+ poses are [x y z yaw]; three numbers are ambiguous (older [x y yaw]?).
                throw new WorldFileException(v.where(), "pose has 3 numbers; write [x y z yaw] (z is ignored)");
            }
        });
        double[] p = e.get("pose").map(v -> v.asTuple(2)).orElse(new double[] {0, 0, 0, 0});
        for (double v : p) {
            if (!(Math.abs(v) <= MAX_COORDINATE)) {
                throw new WorldFileException(e.get("pose").orElseThrow().where(), "pose " + v + " is not a finite number"
                        + " within " + (long) MAX_COORDINATE + " (metres, degrees)");
            }
        }
        double x = p[0];
        double y = p[1];
        double yaw = p.length >= 4 ? Math.toRadians(p[3]) : 0;
        double c = Math.cos(pyaw);
        double s = Math.sin(pyaw);
        return new double[] {px + c * x - s * y, py + s * x + c * y, pyaw + yaw};
    }

    /** The largest coordinate or angle a pose may give: a building, not a continent. */
    static final double MAX_COORDINATE = 10_000;
    /** The largest side of a box or floor plan, in metres. */
    static final double MAX_SIZE = 1_000;
    /** The widest world, in metres: the Controller's map has a cell every 0.1 m (5,000 x 5,000 at most). */
    static final double MAX_SPAN = 500;

    /** @return the [w h] size of an entity, each side more than 0 and at most {@link #MAX_SIZE} m */
    private static double[] size(WorldValue v) {
        double[] size = v.asTuple(2);
        for (int i = 0; i < 2; i++) {
            if (!(size[i] > 0 && size[i] <= MAX_SIZE)) {
                throw new WorldFileException(v.where(), "size " + size[i] + " must be more than 0 and at most "
                        + (long) MAX_SIZE + " m");
            }
        }
        return size;
    }

    /** The whole world must fit the Controller's map: refused before a grid of billions of cells is made. */
    private void checkSpan() {
        double[] b = new WorldModel(file, walls, places, robots, people, ignored).bounds();
        double wide = Math.max(b[2] - b[0], b[3] - b[1]);
        if (!(wide <= MAX_SPAN)) {
            throw new WorldFileException(file.getFileName() + ":1", String.format(java.util.Locale.ROOT,
                    "the world spans %.0f m (walls, places, robot and people's routes); at most %.0f m is simulated"
                    + " (is a pose or size off by a factor?)", wide, MAX_SPAN));
        }
    }

    private void ignoreOthers(WorldEntity e, Set<String> used) {
        e.properties().keySet().stream().filter(k -> !used.contains(k)).forEach(ignored::add);
    }

    private void place(WorldEntity e, double px, double py, double pyaw) {
        ignoreOthers(e, PLACE_KEYS);
        if (!e.has("name")) {
            throw new WorldFileException(e.where(), "place without a name");
        }
        String key = e.name().toLowerCase(java.util.Locale.ROOT);
        if (placeWhere.containsKey(key)) {
            throw new WorldFileException(e.where(), "a second place named " + e.name() + " (the first is at "
                    + placeWhere.get(key) + "); place names must be unique");
        }
        placeWhere.put(key, e.where());
        double[] p = pose(e, px, py, pyaw);
        int id = e.get("id").map(WorldValue::asInt).orElse(-1);
        String label = e.get("label").map(WorldValue::asString).orElse(e.name());
        places.add(new Place(e.name(), id, label, p[0], p[1], p[2]));
    }

    private void person(WorldEntity e) {
        ignoreOthers(e, PERSON_KEYS);
        List<double[]> route = new ArrayList<>();
        if (e.has("route")) {
            WorldValue v = e.get("route").orElseThrow();
            double[] r = v.asTuple(2);
            if (r.length % 2 != 0) {
                throw new WorldFileException(v.where(), "route needs x y pairs, found " + r.length + " numbers");
            }
            for (int i = 0; i < r.length; i += 2) {
                route.add(new double[] {r[i], r[i + 1]});
            }
        } else {
            double[] p = pose(e, 0, 0, 0);
            route.add(new double[] {p[0], p[1]});
        }
        double speed = e.get("speed").map(WorldValue::asDouble).orElse(0.6);
        if (speed <= 0) {
            throw new WorldFileException(e.get("speed").orElseThrow().where(), "speed must be positive (m/s), not " + speed);
        }
        boolean loop = e.get("loop").map(WorldValue::asInt).orElse(1) != 0;
        double start = e.get("start_time").map(WorldValue::asDouble).orElse(0.0);
        double radius = e.get("radius").map(WorldValue::asDouble).orElse(0.25);
        try {
            people.add(new PersonSpec(e.name(), speed, route, loop, start, radius));
        } catch (IllegalArgumentException bad) {
            throw new WorldFileException(e.where(), bad.getMessage());
        }
    }

    private void robot(WorldEntity e, double px, double py, double pyaw) {
        // A second robot makes a fleet (kbh scenario on a fleet world). Stage files often leave robots unnamed:
        // one whose name is taken gets its number in the file ("pioneer2dx-2"), so the world still loads, and a
        // one-robot command still drives the first.
        String name = e.name();
        if (robots.stream().anyMatch(r -> r.name().equals(e.name()))) {
            name = e.name() + "-" + (robots.size() + 1);
            LOG.warn("{}: a second robot named {}, read as {}", e.where(), e.name(), name);
        }
        ignoreOthers(e, ROBOT_KEYS);
        // The sick laser is what SimWorld simulates; sonars, blocks and the rest are not.
        e.children().stream().filter(c -> !c.isA("sicklaser") && !c.isA("laser")).forEach(c -> ignored.add(c.type()));
        double[] p = pose(e, px, py, pyaw);
        double[] size = e.get("size").map(v -> v.asTuple(2)).orElse(new double[] {PIONEER_LENGTH, PIONEER_WIDTH});
        robots.add(new RobotStart(name, p[0], p[1], p[2], size[0], size[1]));
    }

    private void wall(WorldEntity e, double px, double py, double pyaw) {
        ignoreOthers(e, WALL_KEYS);
        double[] p = pose(e, px, py, pyaw);
        boolean solid = e.get("obstacle_return").map(WorldValue::asInt).orElse(1) != 0;
        if (solid && e.has("size")) {
            double[] size = size(e.get("size").orElseThrow());
            walls.add(new Box(p[0], p[1], size[0], size[1], p[2]));
        }
        for (WorldEntity c : e.children()) {
            entity(c, p[0], p[1], p[2]);
        }
    }

    private void floorplan(WorldEntity e, double px, double py, double pyaw) {
        ignoreOthers(e, FLOORPLAN_KEYS);
        double[] p = pose(e, px, py, pyaw);
        WorldValue sizeValue = e.get("size").orElseThrow(() ->
                new WorldFileException(e.where(), "floorplan '" + e.name() + "' needs a size [w h]"));
        double[] size = size(sizeValue);
        if (e.has("bitmap")) {
            WorldValue b = e.get("bitmap").orElseThrow();
            // Stage resolves the bitmap relative to the file that names the world, like includes.
            Path image = WorldFileParser.sibling(file, b.asString(), b.where());
            walls.addAll(FloorplanBitmap.load(image, b.where()).toBoxes(p[0], p[1], size[0], size[1]));
        }
        if (e.get("boundary").map(WorldValue::asInt).orElse(0) != 0) {
            double t = BOUNDARY_THICKNESS;
            double w = size[0];
            double h = size[1];
            walls.add(new Box(p[0], p[1] + h / 2 - t / 2, w, t, 0));
            walls.add(new Box(p[0], p[1] - h / 2 + t / 2, w, t, 0));
            walls.add(new Box(p[0] - w / 2 + t / 2, p[1], t, h, 0));
            walls.add(new Box(p[0] + w / 2 - t / 2, p[1], t, h, 0));
        }
        for (WorldEntity c : e.children()) {
            entity(c, p[0], p[1], p[2]);
        }
    }
}
