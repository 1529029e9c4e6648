package kbh.world;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import kbh.controller.OccupancyGrid;
import kbh.sim.SimWorld;
import kbh.testing.FuzzBudget;
import kbh.testing.FuzzFolder;
import kbh.testing.Hostile;
import kbh.testing.OneLineError;
import kbh.util.KbhHome;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;
import net.jqwik.api.statistics.Statistics;

/**
 * The world file reader fuzzed (issue 15): any Player/Stage world file, the
 * bundled ones and Stage's own mutated, or random text, loads or is refused
 * with one line naming the file and line; and a world that loads can be
 * simulated and mapped, as every command does next, within seconds.
 */
@AddLifecycleHook(FuzzBudget.class)
class WorldFileFuzzTest {
    private static final Duration LIMIT = Duration.ofSeconds(20);
    private static final Path STAGE = KbhHome.get().resolve("../shared/stage").normalize();
    private static Path dir;

    /** A world file to mutate: its text, and the name it has beside the files it includes. */
    private record Seed(String name, String text) {
        @Override
        public String toString() {
            return name;
        }
    }

    private record Case(Seed seed, Hostile.Input input) {
    }

    /** The bundled worlds and Stage's example, in a folder of their own with what they include and their bitmaps. */
    @BeforeContainer
    static void copyWorlds() throws IOException {
        // Mutated Stage files are full of settings KBH ignores: one warning a load would flood the test's output.
        System.setProperty("org.slf4j.simpleLogger.log.kbh.world.WorldLoader", "error");
        dir = FuzzFolder.create("kbh-world-fuzz");
        Path worlds = KbhHome.get().resolve("worlds");
        for (String f : List.of("hospital.world", "office.world", "kbh.inc")) {
            Files.copy(worlds.resolve(f), dir.resolve(f));
        }
        if (Files.isDirectory(STAGE)) {
            for (String f : List.of("simple.world", "pioneer.inc", "map.inc", "sick.inc")) {
                Files.copy(STAGE.resolve(f), dir.resolve(f));
            }
            Files.createSymbolicLink(dir.resolve("bitmaps"), STAGE.resolve("bitmaps"));
        }
    }

    @AfterContainer
    static void removeWorlds() {
        FuzzFolder.delete(dir);
    }

    @Property(tries = 50)
    void aMutatedWorldLoadsOrIsRefusedInOneLine(@ForAll("mutatedWorlds") Case c) throws IOException {
        loadOrRefuse(c);
    }

    @Property(tries = 30)
    void anyTextAsAWorldOrIncludeLoadsOrIsRefusedInOneLine(@ForAll("randomWorlds") Case c) throws IOException {
        loadOrRefuse(c);
    }

    /**
     * A NUL in an include's or a bitmap's name ended in java.nio's InvalidPathException (found by reading the
     * world reader after the scenario fuzzing found the same in a scenario's world line).
     */
    @Example
    void aFileNameWithANulIsRefusedWithItsLine() throws IOException {
        Path file = dir.resolve("nul.world");
        for (String line : List.of("include \"kbh\u0000.inc\"", "floorplan ( size [ 4 4 ] bitmap \"a\u0000.png\" )")) {
            Files.writeString(file, "position ( pose [ 0 0 0 0 ] )\n" + line + "\n");
            var r = OneLineError.expect(LIMIT, "", WorldFileException.class, () -> WorldModel.load(file));
            assertTrue(r.error().getMessage().startsWith("nul.world:2: "), r.error().getMessage());
            assertTrue(r.error().getMessage().endsWith(" is not a file name (nul character not allowed)"),
                    r.error().getMessage());
        }
    }

    private static void loadOrRefuse(Case c) throws IOException {
        // The mutated file takes the place of the one it came from, so that what includes it reads it.
        Path file = dir.resolve("fuzzed-" + c.seed().name());
        Files.write(file, c.input().bytes());
        Path world = c.seed().name().endsWith(".inc") ? including(c.seed().name(), file) : file;
        var r = OneLineError.expect(LIMIT, c.input().text(), WorldFileException.class, () -> {
            WorldModel m = WorldModel.load(world);
            // What every command does with a world next: simulate it and map it for the Controller.
            SimWorld sim = new SimWorld(m);
            sim.command(0.3, 0.2);
            for (int i = 0; i < 40; i++) {
                sim.step();
            }
            new OccupancyGrid(m, 0.1);
            return m;
        });
        Statistics.label("outcome").collect(r.accepted() ? "loaded" : "refused");
        if (!r.accepted()) {
            String m = r.error().getMessage();
            assertTrue(m.matches("[^:]+\\.(world|inc):\\d+: .+"), "the error starts with file:line: " + m);
        }
    }

    /** @return a world file that includes the fuzzed .inc in place of the real one */
    private static Path including(String inc, Path fuzzed) throws IOException {
        String host = inc.equals("kbh.inc") ? "hospital.world" : "simple.world";
        Path world = dir.resolve("fuzzed-host-" + host);
        Files.writeString(world, Files.readString(dir.resolve(host)).replace("\"" + inc + "\"",
                "\"" + fuzzed.getFileName() + "\""));
        return world;
    }

    @Provide
    Arbitrary<Case> mutatedWorlds() {
        return Arbitraries.of(seeds()).flatMap(s -> Hostile.mutationsOf(List.of(s.text()), WORDS)
                .map(i -> new Case(s, i)));
    }

    @Provide
    Arbitrary<Case> randomWorlds() {
        return Arbitraries.of(seeds()).flatMap(s -> Hostile.randomText().map(i -> new Case(s, i)));
    }

    /** Words of the world-file format and of the bundled worlds, spliced in at random. */
    private static final List<String> WORDS = List.of("include \"kbh.inc\"", "include \"fuzzed-hospital.world\"",
            "include \"/etc/passwd\"", "include \"bitmaps\"", "define box model ( size [ 1 1 0.5 ] )",
            "define loop loop ( )", "model ( ", "floorplan ( ", "place ( ", "person ( ", "position ( ",
            "pioneer2dx ( ", "sicklaser ( ", "window ( ", "name \"x\"", "size [ 1 1 ]", "size [ 0 0 ]",
            "pose [ 1 2 0 45 ]", "pose [ 1 2 45 ]", "pose [ ]", "bitmap \"bitmaps/cave.png\"",
            "bitmap \"bitmaps/nothing.png\"", "bitmap \"hospital.world\"", "boundary 1", "obstacle_return 0",
            "speed 0.6", "route [ 0 0 1 1 ]", "route [ 0 0 1 ]", "loop 1", "start_time 5", "radius 0.3",
            "id 101", "label \"Room\"", "point[0] [ 1 2 ]", "[ 1 2 3 4 5 6 7 8 9 ]", ")", "(", "]", "[");

    private static List<Seed> seeds() {
        List<Seed> out = new ArrayList<>();
        List<String> names = new ArrayList<>(List.of("hospital.world", "office.world", "kbh.inc"));
        if (Files.isDirectory(STAGE)) {
            names.addAll(List.of("simple.world", "map.inc", "pioneer.inc", "sick.inc"));
        }
        for (String n : names) {
            try {
                out.add(new Seed(n, Files.readString(dir.resolve(n))));
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        }
        return out;
    }
}
