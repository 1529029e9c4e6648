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
        int code = cl.execute("bench", "sim", "--seconds", "5", "--runs", "1", "--walkers", "0,3", "--out",
                dir.toString());
        assertEquals(0, code, out.toString());
        List<String> rows = Files.readAllLines(dir.resolve("sim.csv"));
        assertEquals(8, rows.size(), String.join("\n", rows));
        assertEquals("what,laser,sim_seconds,runs,median_wall_seconds,median_real_time_factor,"
                + "before_median_wall_seconds,speed_up", rows.get(0));
        // Every tour is timed by the method before issue 28 too; the scenario is not.
        assertTrue(rows.get(1).matches("hospital\\.world tour,true,5,1,\\d+\\.\\d{4},\\d+\\.\\d,"
                + "\\d+\\.\\d{4},\\d+\\.\\d{2}"), rows.get(1));
        assertTrue(rows.get(6).startsWith("\"hospital.world tour, 3 walkers\",true,5,1,"), rows.get(6));
        assertTrue(rows.get(7).matches("hospital scenario,true,\\d+,1,\\d+\\.\\d{4},\\d+\\.\\d,,"), rows.get(7));
    }

    @Test
    void theCrowdWalksTheCorridorsAndIsTheSameEveryTime() {
        kbh.world.WorldModel hospital = kbh.world.WorldModel.load(kbh.util.KbhHome.worlds().resolve("hospital.world"));
        kbh.world.WorldModel crowd = kbh.bench.SimBenchmark.crowded(hospital, 50);
        assertEquals(hospital.people().size() + 50, crowd.people().size());
        for (kbh.world.PersonSpec p : crowd.people().subList(hospital.people().size(), crowd.people().size())) {
            assertTrue(p.route().stream().allMatch(xy -> Math.abs(xy[1]) <= 0.8 + 1e-9), p.name() + " leaves the corridor");
        }
        assertEquals(crowd.people().get(7).speed(), kbh.bench.SimBenchmark.crowded(hospital, 50).people().get(7).speed());
    }

    @Test
    void aCrowdOutOfRangeIsRefused(@TempDir Path dir) {
        CommandLine cl = Kbh.commandLine();
        StringWriter err = new StringWriter();
        cl.setErr(new PrintWriter(err, true));
        assertEquals(2, cl.execute("bench", "sim", "--walkers", "-1", "--out", dir.toString()));
        assertTrue(err.toString().contains("--walkers from 0 to 1000"), err.toString());
    }
}
