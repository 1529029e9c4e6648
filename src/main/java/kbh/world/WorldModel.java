package kbh.world;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeSet;

/**
 * The physical environment the robot serves in (the thesis's Stage world: map, named locations,
 * robot start, walking people), loaded from a Stage-syntax world file by {@link WorldLoader}.
 */
public final class WorldModel {
    private final Path source;
    private final List<Box> walls;
    private final List<Place> places;
    private final List<RobotStart> robots;
    private final List<PersonSpec> people;
    private final SortedSet<String> ignoredSettings;

    public WorldModel(Path source, List<Box> walls, List<Place> places, RobotStart robot,
                      List<PersonSpec> people, Set<String> ignoredSettings) {
        this(source, walls, places, List.of(robot), people, ignoredSettings);
    }

    /** @param robots every robot of the world, in file order: the first is {@link #robot()}, a fleet has more */
    public WorldModel(Path source, List<Box> walls, List<Place> places, List<RobotStart> robots,
                      List<PersonSpec> people, Set<String> ignoredSettings) {
        if (robots.isEmpty()) {
            throw new IllegalArgumentException("a world has at least one robot");
        }
        this.source = source;
        this.walls = List.copyOf(walls);
        this.places = List.copyOf(places);
        this.robots = List.copyOf(robots);
        this.people = List.copyOf(people);
        this.ignoredSettings = java.util.Collections.unmodifiableSortedSet(new TreeSet<>(ignoredSettings));
    }

    /** Loads a world file; see worlds/README.md for the format. */
    public static WorldModel load(Path file) {
        return WorldLoader.load(file);
    }

    /** @return the same world with the robot starting elsewhere (e.g. {@code kbh goto --from}) */
    public WorldModel withRobotStart(double x, double y, double yaw) {
        RobotStart robot = robot();
        RobotStart r = new RobotStart(robot.name(), x, y, yaw, robot.length(), robot.width());
        return new WorldModel(source, walls, places, r, people, ignoredSettings);
    }

    /** @return the same world as one robot of its fleet sees it: that robot is its {@link #robot()}, the only one */
    public WorldModel asSeenBy(RobotStart robot) {
        return new WorldModel(source, walls, places, robot, people, ignoredSettings);
    }

    /** @return the same world with other people walking in it */
    public WorldModel withPeople(List<PersonSpec> others) {
        return new WorldModel(source, walls, places, robots, others, ignoredSettings);
    }

    public Path source() {
        return source;
    }

    /** @return every static obstacle: box models, merged floor-plan pixels and boundaries */
    public List<Box> walls() {
        return walls;
    }

    public List<Place> places() {
        return places;
    }

    /** @return the robot, or the first of a fleet */
    public RobotStart robot() {
        return robots.get(0);
    }

    /** @return every robot, in file order (one, unless the world holds a fleet) */
    public List<RobotStart> robots() {
        return robots;
    }

    public List<PersonSpec> people() {
        return people;
    }

    /** @return the Stage settings and model types that were read but are not simulated */
    public SortedSet<String> ignoredSettings() {
        return ignoredSettings;
    }

    /**
     * Finds a place by name, then by id, then by label, ignoring case.
     *
     * @param key e.g. "femaleWard", "109" or "Female Ward"
     */
    public Optional<Place> findPlace(String key) {
        String k = key.trim();
        for (Place p : places) {
            if (p.name().equalsIgnoreCase(k)) {
                return Optional.of(p);
            }
        }
        for (Place p : places) {
            if (p.id() >= 0 && Integer.toString(p.id()).equals(k)) {
                return Optional.of(p);
            }
        }
        for (Place p : places) {
            if (p.label() != null && p.label().equalsIgnoreCase(k)) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** @return the first place with this id */
    public Optional<Place> findPlace(int id) {
        return places.stream().filter(p -> p.id() == id).findFirst();
    }

    /** @return place names in file order, for "unknown place" messages */
    public List<String> placeNames() {
        List<String> names = new ArrayList<>();
        places.forEach(p -> names.add(p.name()));
        return names;
    }

    /** @return minX, minY, maxX, maxY over walls, places, robot and people routes */
    public double[] bounds() {
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (Box w : walls) {
            double[] c = w.corners();
            for (int i = 0; i < 8; i += 2) {
                grow(b, c[i], c[i + 1]);
            }
        }
        places.forEach(p -> grow(b, p.x(), p.y()));
        for (RobotStart robot : robots) {
            grow(b, robot.x(), robot.y());
        }
        people.forEach(p -> p.route().forEach(pt -> grow(b, pt[0], pt[1])));
        return b;
    }

    private static void grow(double[] b, double x, double y) {
        b[0] = Math.min(b[0], x);
        b[1] = Math.min(b[1], y);
        b[2] = Math.max(b[2], x);
        b[3] = Math.max(b[3], y);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "WorldModel[%s: %d walls, %d places, %d people]",
                source.getFileName(), walls.size(), places.size(), people.size());
    }
}
