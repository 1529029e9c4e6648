package kbh.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Real Player/Stage files load: simple.world with cave.png, and Stage's hospital floor plan. */
class StageWorldsTest {
    /** @return ../shared/stage beside the project; tests using it are skipped when it is absent */
    static Path stage() {
        Path p = Path.of(System.getProperty("kbh.home", ".")).resolve("../shared/stage").normalize();
        assumeTrue(Files.isDirectory(p), "no Stage test data at " + p);
        return p;
    }

    @Test
    void simpleWorldWithCaveBitmap() {
        WorldModel m = WorldModel.load(stage().resolve("simple.world"));
        assertEquals("r0", m.robot().name());
        assertEquals(-6.946, m.robot().x(), 1e-9);
        assertEquals(Math.toRadians(45), m.robot().yaw(), 1e-9);
        assertEquals(0.44, m.robot().length(), 1e-9);
        assertTrue(m.walls().size() > 50 && m.walls().size() < 3000, "walls: " + m.walls().size());
        double[] b = m.bounds();
        assertEquals(-8, b[0], 0.05);
        assertEquals(8, b[3], 0.05);
        assertTrue(m.ignoredSettings().containsAll(java.util.List.of("window", "quit_time", "ctrl", "localization")),
                m.ignoredSettings().toString());
    }

    /** A world file of ours that uses Stage's hospital floor plan, as Stage's hosp_wifi.world does. */
    static Path hospitalSectionWorld(Path dir) throws IOException {
        Path bitmap = stage().resolve("bitmaps/hospital_section.png").toAbsolutePath();
        Path w = dir.resolve("section.world");
        Files.writeString(w, """
                floorplan ( name "hospital" size [ 40 18 0.8 ] pose [ 0 0 0 0 ] bitmap "%s" boundary 1 )
                position ( name "r" pose [ -8.95 3.31 0 0 ] )
                place ( name "eastHall" pose [ 13.15 3.31 0 0 ] )
                """.formatted(dir.relativize(bitmap).toString().replace('\\', '/')));
        return w;
    }

    @Test
    void hospitalSectionBitmapStaysCheap(@TempDir Path dir) throws IOException {
        WorldModel m = WorldModel.load(hospitalSectionWorld(dir));
        // 1086 x 443 pixels merged into rectangles: a few thousand boxes, not half a million.
        assertTrue(m.walls().size() > 100 && m.walls().size() < 6000, "walls: " + m.walls().size());
        double[] b = m.bounds();
        assertEquals(-20, b[0], 0.01);
        assertEquals(20, b[2], 0.01);
        assertEquals(-9, b[1], 0.01);
        assertEquals(9, b[3], 0.01);
    }
}
