package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.cli.Kbh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code kbh bench sim} runs (a few simulated seconds; no timing is asserted). */
class SimBenchSmokeTest {
    @Test
    void writesOneRowPerWorldLaserAndTheScenario(@TempDir Path dir) throws IOException {
        CommandLine cl = Kbh.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        int code = cl.execute("bench", "sim", "--seconds", "5", "--runs", "1", "--out", dir.toString());
        assertEquals(0, code, out.toString());
        List<String> rows = Files.readAllLines(dir.resolve("sim.csv"));
        assertEquals(6, rows.size(), String.join("\n", rows));
        assertEquals("what,laser,sim_seconds,runs,median_wall_seconds,median_real_time_factor", rows.get(0));
        assertTrue(rows.get(1).matches("hospital\\.world tour,true,5,1,\\d+\\.\\d{4},\\d+\\.\\d"), rows.get(1));
        assertTrue(rows.get(5).startsWith("hospital scenario,true,"), rows.get(5));
    }
}
