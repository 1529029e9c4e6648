package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import javax.imageio.ImageIO;
import kbh.cli.BenchCommand;
import kbh.cli.ExitCodes;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code kbh bench planner} on a tiny grid: the CSV has a row per point, backend and Policy-Base folder
 * (office through jpl, swipl; office-scalable through jpl in a child JVM, and swipl; the Java floor once),
 * the PNGs are images.
 */
class PlannerBenchSmokeTest {
    @TempDir
    Path out;

    @Test
    void tinyGridWritesCsvAndPlots() throws Exception {
        System.setProperty("java.awt.headless", "true");
        BenchCommand.Planner planner = new BenchCommand.Planner();
        planner.grid(new PlannerBenchmark.Grid(List.of(17, 50), List.of(7, 10),
                List.of(new int[] {10, 17}, new int[] {7, 50}), 3), Sampler.tiny());
        CommandLine cl = new CommandLine(planner);
        StringWriter so = new StringWriter();
        StringWriter se = new StringWriter();
        cl.setOut(new PrintWriter(so, true));
        cl.setErr(new PrintWriter(se, true));
        int code = cl.execute("--out", out.toString());
        assertEquals(ExitCodes.OK, code, se.toString());

        List<String> lines = Files.readAllLines(out.resolve("planner.csv"));
        assertEquals("set,persons,objects,rules,backend,kb,reps,median_ms,p95_ms", lines.get(0));
        // 2 x 2 grid points with all policies, plus confid and confid_urgent at the two EDBs: 8 points x
        // (jpl, swipl) x (office, office-scalable) + java
        assertEquals(1 + 8 * 5, lines.size(), String.join("\n", lines));
        Set<String> keys = lines.stream().skip(1).map(l -> {
            String[] f = l.split(",");
            return f[0] + "/" + f[1] + "/" + f[2] + "/" + f[4] + "/" + f[5];
        }).collect(Collectors.toSet());
        for (String b : List.of("jpl/office", "swipl/office", "java/-", "jpl/office-scalable", "swipl/office-scalable")) {
            assertTrue(keys.contains("all/50/7/" + b), keys.toString());
            assertTrue(keys.contains("confid/17/10/" + b), keys.toString());
            assertTrue(keys.contains("confid_urgent/50/7/" + b), keys.toString());
        }
        for (String l : lines.subList(1, lines.size())) {
            String[] f = l.split(",");
            assertEquals(9, f.length, l);
            assertTrue(Integer.parseInt(f[3]) > 0, "rules counted: " + l);
            assertEquals(2, Integer.parseInt(f[6]), "reps: " + l);
            assertTrue(Double.parseDouble(f[7]) >= 0 && Double.parseDouble(f[8]) >= Double.parseDouble(f[7]), l);
        }
        for (String png : List.of("fig-5.4-1.png", "fig-5.4-2.png", "growth.png")) {
            Path f = out.resolve(png);
            assertTrue(Files.size(f) > 1000, png);
            BufferedImage img = ImageIO.read(f.toFile());
            assertNotNull(img, png);
            assertTrue(img.getWidth() > 100 && img.getHeight() > 100, png);
        }
        String text = so.toString();
        assertTrue(text.contains("IDB rules reached"), text);
        assertTrue(text.contains("confid_urgent"), text);
        // JPL and swipl are measured point by point, one beside the other; the ratio at the largest point is printed
        assertTrue(text.matches("(?s).*largest point, 50 persons / 10 objects, office: JPL/swipl \\d+\\.\\d\\d .*"), text);
        assertTrue(text.contains("largest point, 50 persons / 10 objects, office-scalable: JPL/swipl "), text);
        assertTrue(text.contains("highest JPL/swipl over the grid, office: "), text);
    }
}
