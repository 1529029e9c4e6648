package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code kbh goto}: exit codes and what it prints. */
class GotoCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new GotoCommand());
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    @Test
    void drivesBetweenHospitalPlacesAndDrawsTheTrajectory(@TempDir Path dir) {
        Path png = dir.resolve("goto.png");
        int code = run("--from", "nursesRoom", "--to", "Female Ward", "--png", png.toString());
        assertEquals(ExitCodes.OK, code, err.toString());
        String text = out.toString();
        assertTrue(text.contains("ARRIVED"), text);
        assertTrue(text.contains("nursesRoom (101) -> femaleWard (109)"), text);
        assertTrue(text.matches("(?s).*simulated time: +00:00:\\d\\d\\.\\d \\(\\d+\\.\\d\\d s\\).*"), text);
        assertTrue(text.contains("path length:") && text.contains("closest approach:") && text.contains("final pose:"), text);
        assertTrue(Files.isRegularFile(png));
    }

    @Test
    void acceptsMetresAndPrintsJson() {
        int code = run("--from=-10.05,0", "--to", "109", "--json");
        assertEquals(ExitCodes.OK, code, err.toString());
        String json = out.toString().trim();
        assertTrue(json.startsWith("{\"outcome\":\"ARRIVED\",\"from\":\"(-10.05, 0.00)\",\"to\":\"femaleWard (109)\""), json);
        assertTrue(json.contains("\"finalPose\":{\"x\":"), json);
    }

    @Test
    void unknownPlaceIsOneLineNamingItAndTheKnownPlaces() {
        int code = run("--to", "kitchen");
        assertEquals(ExitCodes.BAD_INPUT, code);
        String e = err.toString().trim();
        assertEquals(1, e.lines().count(), e);
        assertTrue(e.contains("'kitchen'") && e.contains("femaleWard") && e.contains("hospitalExit"), e);
    }

    @Test
    void unreachableGoalExitsOne(@TempDir Path dir) throws Exception {
        Path w = dir.resolve("box.world");
        Files.writeString(w, """
                position ( pose [ 0 0 0 0 ] )
                model ( pose [ 0 5 0 0 ] size [ 10 0.2 0.5 ] )
                model ( pose [ 0 -5 0 0 ] size [ 10 0.2 0.5 ] )
                model ( pose [ 5 0 0 0 ] size [ 0.2 10 0.5 ] )
                model ( pose [ -5 0 0 0 ] size [ 0.2 10 0.5 ] )
                model ( pose [ 3 0 0 0 ] size [ 0.2 10 0.5 ] )
                place ( name "beyond" pose [ 4 0 0 0 ] )
                """);
        int code = run("--world", w.toString(), "--to", "beyond");
        assertEquals(ExitCodes.REJECTED, code);
        assertTrue(out.toString().contains("UNREACHABLE"), out.toString());
    }

    @Test
    void badWorldFileExitsTwo(@TempDir Path dir) throws Exception {
        Path w = dir.resolve("bad.world");
        Files.writeString(w, "model (\n");
        assertEquals(ExitCodes.BAD_INPUT, run("--world", w.toString(), "--to", "x"));
        assertTrue(err.toString().contains("bad.world:1"), err.toString());
        assertEquals("00:01:50.0", GotoCommand.clock(110));
    }
}
