package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * World files with extreme numbers get one line naming the file and line
 * (issue 15, defect 3): a wall of 1e6 m ran out of memory, -1e308 printed
 * "kbh: -112", 99999999 an index out of bounds; a wall 100 km away made a
 * 6 GB map; 100,000 nested models overflowed the stack; a huge --scale ran
 * out of memory.
 */
class WorldNumbersTest {
    private static final String ROBOT = "position ( name \"r0\" pose [ 0 0 0 0 ] )\n";

    private static CliRunner places(Path dir, String body) throws Exception {
        Path f = dir.resolve("w.world");
        Files.writeString(f, ROBOT + body);
        return assertTimeoutPreemptively(Duration.ofSeconds(30), () -> CliRunner.run("world", "places", f.toString()));
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "model ( name \"w\" size [ 1e6 1 ] pose [ 3 0 0 0 ] )|size 1000000.0 must be more than 0 and at most 1000 m",
        "model ( name \"w\" size [ -1e308 1 ] pose [ 3 0 0 0 ] )|must be more than 0",
        "model ( name \"w\" size [ 99999999 1 ] pose [ 3 0 0 0 ] )|at most 1000 m",
        "model ( name \"w\" size [ 1 1 ] pose [ NaN 0 0 0 ] )|is not a number",
        "model ( name \"w\" size [ 1 1 ] pose [ 3 100000 0 0 ] )|is not a finite number within 10000",
        "model ( name \"w\" size [ 1 1 ] pose [ 3 9000 0 0 ] )|the world spans 9001 m",
    })
    void extremeNumbersAreNamed(String wall, String said, @TempDir Path dir) throws Exception {
        CliRunner r = places(dir, wall + "\n");
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains("w.world:") && r.err().contains(said), r.err());
        assertTrue(!r.err().contains("Exception") && !r.err().contains("Error"), r.err());
    }

    @Test
    void deeplyNestedModelsAreRefused(@TempDir Path dir) throws Exception {
        CliRunner r = places(dir, "model ( ".repeat(100_000) + ")".repeat(100_000) + "\n");
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("models nested more than 64 deep"), r.err());
    }

    @Test
    void aRenderScaleOutOfRangeIsRefused(@TempDir Path dir) throws Exception {
        Path world = Path.of(System.getProperty("kbh.home", ".")).resolve("worlds/hospital.world");
        for (String scale : new String[] {"0", "-1", "NaN", "1e6"}) {
            CliRunner r = CliRunner.run("world", "render", world.toString(), "-o", dir.resolve("x.png").toString(),
                    "--scale", scale);
            assertEquals(2, r.code(), scale + ": " + r.err());
            assertTrue(r.err().contains("--scale must be from 1 to 400"), r.err());
            assertTrue(!Files.exists(dir.resolve("x.png")), "an image was written at --scale " + scale);
        }
        CliRunner big = CliRunner.run("world", "render", world.toString(), "-o", dir.resolve("y.png").toString(),
                "--scale", "400");
        assertEquals(2, big.code(), big.err());
        assertTrue(big.err().contains("million pixels"), big.err());
    }
}
