package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * A point given as x,y is checked before the robot moves (issue 15, defect
 * 7): NaN or Infinity printed "localizationError":NaN, a point inside a wall
 * was driven at for 41 s; and in a world with no walls at all every goal was
 * unreachable, because the robot stood on the map's edge.
 */
class GotoPointsTest {
    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "NaN,NaN|is not inside the world",
        "Infinity,0|is not inside the world",
        "999,0|is not inside the world",
        "0,8|lies inside a wall or obstacle",
    })
    void aPointTheRobotCannotGoToIsRefusedAtOnce(String point, String said) {
        CliRunner r = CliRunner.run("goto", "--to", point, "--json");
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains("the point '" + point + "' " + said), r.err());
        assertTrue(!r.out().contains("NaN"), r.out());
    }

    @Test
    void aStartPointThatIsNotANumberIsRefusedWithOneLine() {
        CliRunner r = CliRunner.run("goto", "--from=NaN,NaN", "--to", "vipCabin", "--json");
        assertEquals(2, r.code(), r.out() + r.err());
        assertEquals("", r.out());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().contains("the point 'NaN,NaN' is not inside the world"), r.err());
    }

    @Test
    void aWorldWithoutWallsIsOpenSpace(@TempDir Path dir) throws Exception {
        Path world = dir.resolve("open.world");
        Files.writeString(world, "position ( name \"r0\" pose [ 0 0 0 0 ] )\nplace ( name \"a\" pose [ 5 3 0 0 ] )\n");
        CliRunner r = CliRunner.run("goto", "--world", world.toString(), "--to", "a");
        assertEquals(0, r.code(), r.out() + r.err());
        assertTrue(r.out().contains("ARRIVED"), r.out());
    }
}
