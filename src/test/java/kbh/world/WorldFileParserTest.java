package kbh.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The Stage world-file syntax: includes, macros, tuples, indexed keys, and errors naming file:line. */
class WorldFileParserTest {
    @TempDir
    Path dir;

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.createDirectories(p.getParent());
        Files.writeString(p, text);
        return p;
    }

    @Test
    void includesAreRelativeToTheIncludingFileAndMacrosInherit() throws IOException {
        write("inc/base.inc", "include \"more.inc\"\ndefine thing model ( size [1 2 3] color \"red\" )\n");
        write("inc/more.inc", "# comment only\ndefine bigthing thing ( size [4 5 6] )\n");
        Path main = write("main.world", """
                include "inc/base.inc"   # relative to main.world
                quit_time 3600
                bigthing ( name "b" pose [ 1 2 0 90 ] point[0] [ -0.2 0.12 ] label "x y" block ( points 4 ) )
                """);
        WorldFileParser.Parsed p = WorldFileParser.parse(main);
        assertEquals(3600, p.globals().get("quit_time").asDouble());
        WorldEntity b = p.entities().get(0);
        assertEquals(List.of("bigthing", "thing", "model"), b.kinds());
        assertTrue(b.isA("model"));
        assertEquals(4, b.get("size").orElseThrow().asTuple(3)[0]); // child overrides parent
        assertEquals("red", b.get("color").orElseThrow().asString()); // inherited
        assertEquals(-0.2, b.get("point[0]").orElseThrow().asTuple(2)[0]);
        assertEquals("x y", b.get("label").orElseThrow().asString());
        assertEquals(90, b.get("pose").orElseThrow().asTuple(4)[3]);
        assertEquals("block", b.children().get(0).type());
        assertEquals("b", b.name());
    }

    @Test
    void missingIncludeNamesFileAndLine() throws IOException {
        Path main = write("main.world", "# one\n\ninclude \"nope.inc\"\n");
        WorldFileException e = assertThrows(WorldFileException.class, () -> WorldFileParser.parse(main));
        assertTrue(e.getMessage().startsWith("main.world:3:"), e.getMessage());
        assertTrue(e.getMessage().contains("nope.inc"), e.getMessage());
    }

    @Test
    void unbalancedParenthesisNamesFileAndLine() throws IOException {
        Path open = write("open.world", "model\n(\n  size [1 1]\n");
        WorldFileException e = assertThrows(WorldFileException.class, () -> WorldFileParser.parse(open));
        assertTrue(e.getMessage().startsWith("open.world:1:") && e.getMessage().contains("unbalanced"), e.getMessage());
        Path extra = write("extra.world", "model ( size [1 1] )\n)\n");
        e = assertThrows(WorldFileException.class, () -> WorldFileParser.parse(extra));
        assertTrue(e.getMessage().startsWith("extra.world:2:") && e.getMessage().contains("unbalanced"), e.getMessage());
    }

    @Test
    void badTupleNamesFileAndLine() throws IOException {
        Path bad = write("bad.world", "model (\n  pose [ 1 2 ( ]\n)\n");
        WorldFileException e = assertThrows(WorldFileException.class, () -> WorldFileParser.parse(bad));
        assertTrue(e.getMessage().startsWith("bad.world:2:") && e.getMessage().contains("tuple"), e.getMessage());
        Path word = write("word.world", "position ( pose [ 1 two 0 0 ] )\n");
        e = assertThrows(WorldFileException.class, () -> WorldModel.load(word));
        assertTrue(e.getMessage().startsWith("word.world:1:"), e.getMessage());
    }

    @Test
    void missingBitmapNamesFileAndLine() throws IOException {
        Path w = write("map.world", "position ( pose [0 0 0 0] )\nfloorplan (\n  size [10 10]\n  bitmap \"none.png\"\n)\n");
        WorldFileException e = assertThrows(WorldFileException.class, () -> WorldModel.load(w));
        assertTrue(e.getMessage().startsWith("map.world:4:") && e.getMessage().contains("none.png"), e.getMessage());
    }

    @Test
    void unknownStageSettingsAreCollectedForOneWarning() throws IOException {
        Path w = write("w.world", """
                window ( size [ 600 600 ] scale 30 )
                quit_time 10
                position ( name "r" pose [ 1 1 0 0 ] ctrl "wander" localization "gps" sicklaser ( pose [0 0 0 0] ) )
                model ( pose [ 5 0 0 0 ] size [ 1 10 0.5 ] color "gray30" gui_nose 0 )
                """);
        WorldModel m = WorldModel.load(w);
        assertTrue(m.ignoredSettings().containsAll(List.of("window", "quit_time", "ctrl", "localization", "color", "gui_nose")),
                m.ignoredSettings().toString());
        assertEquals(1, m.walls().size());
    }

    @Test
    void placesAreFoundByNameIdAndLabelIgnoringCase() throws IOException {
        Path w = write("p.world", """
                position ( pose [ 0 0 0 0 ] )
                place ( name "femaleWard" id 109 label "Female Ward" pose [ 3 4 0 90 ] )
                place ( name "8406" id 8406 label "Room 8406" pose [ 1 1 0 0 ] )
                """);
        WorldModel m = WorldModel.load(w);
        Place fw = m.findPlace("FEMALEWARD").orElseThrow();
        assertEquals(fw, m.findPlace("109").orElseThrow());
        assertEquals(fw, m.findPlace(109).orElseThrow());
        assertEquals(fw, m.findPlace("female ward").orElseThrow());
        assertEquals(Math.PI / 2, fw.yaw(), 1e-12);
        assertEquals("8406", m.findPlace("room 8406").orElseThrow().name());
        assertTrue(m.findPlace("kitchen").isEmpty());
    }

    @Test
    void placesThatCouldNeverBeReachedOrNamedTwiceAreRefusedWithFileAndLine() throws IOException {
        String robot = "position ( pose [ 0 0 0 0 ] )\n";
        Path inWall = write("wall.world", robot + "model ( pose [ 5 0 0 0 ] size [ 2 2 1 ] )\n"
                + "place ( name \"desk\" pose [ 5.5 0.5 0 0 ] )\n");
        WorldFileException e = assertThrows(WorldFileException.class, () -> WorldModel.load(inWall));
        assertTrue(e.getMessage().startsWith("wall.world:3:"), e.getMessage());
        assertTrue(e.getMessage().contains("place desk at (5.50, 0.50) lies inside a wall"), e.getMessage());

        Path twice = write("twice.world", robot + "place ( name \"a\" pose [ 1 0 0 0 ] )\nplace ( name \"A\" pose [ 2 0 0 0 ] )\n");
        e = assertThrows(WorldFileException.class, () -> WorldModel.load(twice));
        assertTrue(e.getMessage().contains("a second place named A (the first is at twice.world:2"), e.getMessage());

        Path threeNumbers = write("pose.world", robot + "place ( name \"a\" pose [ 1 0 90 ] )\n");
        e = assertThrows(WorldFileException.class, () -> WorldModel.load(threeNumbers));
        assertTrue(e.getMessage().contains("pose has 3 numbers"), e.getMessage());

        Path backwards = write("walker.world", robot + "person ( name \"p\" speed -1 route [ 1 1 2 2 ] )\n");
        e = assertThrows(WorldFileException.class, () -> WorldModel.load(backwards));
        assertTrue(e.getMessage().contains("speed must be positive"), e.getMessage());
    }
}
