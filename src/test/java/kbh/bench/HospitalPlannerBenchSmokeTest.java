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
import kbh.cli.Kbh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code kbh bench planner --policy hospital} on a tiny grid: the CSV has a row per point, set and backend,
 * the plot is an image, the summary compares growth; a wrong {@code --policy} word, or an office-only option
 * with the hospital, gets one line and exit 2.
 */
class HospitalPlannerBenchSmokeTest {
    @TempDir
    Path out;

    @Test
    void tinyGridWritesCsvAndPlot() throws Exception {
        System.setProperty("java.awt.headless", "true");
        BenchCommand.Planner planner = new BenchCommand.Planner();
        planner.hospitalGrid(new HospitalPlannerBenchmark.Grid(List.of(10, 30)), Sampler.tiny());
        CommandLine cl = new CommandLine(planner);
        StringWriter so = new StringWriter();
        StringWriter se = new StringWriter();
        cl.setOut(new PrintWriter(so, true));
        cl.setErr(new PrintWriter(se, true));
        int code = cl.execute("--policy", "hospital", "--out", out.toString());
        assertEquals(ExitCodes.OK, code, se.toString());

        List<String> lines = Files.readAllLines(out.resolve("planner-hospital.csv"));
        assertEquals("set,requests,users,backend,kb,reps,median_ms,p95_ms", lines.get(0));
        // 2 points x (plan, plan_checked) x (jpl, swipl) + the Java floor's plan at each point
        assertEquals(1 + 2 * 5, lines.size(), String.join("\n", lines));
        Set<String> keys = lines.stream().skip(1).map(l -> {
            String[] f = l.split(",");
            return f[0] + "/" + f[1] + "/" + f[3] + "/" + f[4];
        }).collect(Collectors.toSet());
        for (int n : List.of(10, 30)) {
            for (String k : List.of("plan/" + n + "/jpl/hospital", "plan/" + n + "/swipl/hospital",
                    "plan/" + n + "/java/-", "plan_checked/" + n + "/jpl/hospital",
                    "plan_checked/" + n + "/swipl/hospital")) {
                assertTrue(keys.contains(k), k + " in " + keys);
            }
        }
        for (String l : lines.subList(1, lines.size())) {
            String[] f = l.split(",");
            assertEquals(8, f.length, l);
            assertEquals(Integer.parseInt(f[1]) == 10 ? 5 : 15, Integer.parseInt(f[2]), "users: " + l);
            assertEquals(2, Integer.parseInt(f[5]), "reps: " + l);
            assertTrue(Double.parseDouble(f[6]) > 0 && Double.parseDouble(f[7]) >= Double.parseDouble(f[6]), l);
        }
        Path png = out.resolve("growth-hospital.png");
        BufferedImage img = ImageIO.read(png.toFile());
        assertNotNull(img);
        assertTrue(img.getWidth() > 100 && img.getHeight() > 100);
        String text = so.toString();
        assertTrue(text.contains("growth of plan, jpl, 10 -> 30 requests: time x"), text);
        assertTrue(text.contains("largest point, 30 requests, plan: JPL "), text);
    }

    @Test
    void aWrongPolicyWordGetsOneLine() {
        StringWriter so = new StringWriter();
        StringWriter se = new StringWriter();
        CommandLine cl = Kbh.commandLine();
        cl.setOut(new PrintWriter(so, true));
        cl.setErr(new PrintWriter(se, true));
        int code = cl.execute("bench", "planner", "--policy", "clinic", "--out", out.toString());
        assertEquals(ExitCodes.BAD_INPUT, code);
        assertEquals("kbh: --policy must be office or hospital, not 'clinic'\n", se.toString());
        assertEquals("", so.toString());
    }

    @Test
    void anOfficeOptionWithTheHospitalGetsOneLine() {
        StringWriter se = new StringWriter();
        CommandLine cl = Kbh.commandLine();
        cl.setOut(new PrintWriter(new StringWriter(), true));
        cl.setErr(new PrintWriter(se, true));
        int code = cl.execute("bench", "planner", "--policy", "hospital", "--rooms", "4", "--out", out.toString());
        assertEquals(ExitCodes.BAD_INPUT, code);
        assertEquals("kbh: --rooms is an option of the office benchmark, not of --policy hospital\n", se.toString());
    }
}
