package kbh.cli;

import kbh.util.KbhHome;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code kbh world render} and {@code kbh world places}. */
class WorldCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new WorldCommand());
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    private static String world(String name) {
        return KbhHome.worlds().resolve(name).toString();
    }

    @Test
    void rendersAWorldToPng(@TempDir Path dir) throws Exception {
        Path png = dir.resolve("hospital.png");
        assertEquals(ExitCodes.OK, run("render", world("hospital.world"), "-o", png.toString()), err.toString());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(40.2 * 25 + 60, img.getWidth(), 2); // 40 m plus the outer walls at 25 px/m, plus margins
    }

    @Test
    void aMissingOutputFolderIsAnErrorNotMade(@TempDir Path dir) {
        Path png = dir.resolve("no-such-folder").resolve("hospital.png");
        assertEquals(ExitCodes.BAD_INPUT, run("render", world("hospital.world"), "-o", png.toString()));
        assertTrue(err.toString().contains("the folder " + png.getParent() + " does not exist; create it first"),
                err.toString());
        assertTrue(!java.nio.file.Files.exists(png.getParent()), "the folder was made");
    }

    @Test
    void listsPlacesWithIdsAndCoordinates() {
        assertEquals(ExitCodes.OK, run("places", world("office.world")), err.toString());
        String text = out.toString();
        assertTrue(text.contains("secretaryDesk"), text);
        assertTrue(text.matches("(?s).*\\n8406 +8406 +Room 8406 +4\\.00 +4\\.30.*"), text);
    }

    @Test
    void missingFileExitsTwo() {
        assertEquals(ExitCodes.BAD_INPUT, run("places", "no/such.world"));
        assertTrue(err.toString().contains("no world file"), err.toString());
    }
}
