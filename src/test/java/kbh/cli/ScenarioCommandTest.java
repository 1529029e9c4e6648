package kbh.cli;

import kbh.util.KbhHome;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code kbh scenario} on the hospital (its own JVM): JSON lines, the map, a user's scenario file, bad files. */
class ScenarioCommandTest {
    @Test
    void jsonLinesAndPng(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("run.png");
        CliRunner r = CliRunner.run("scenario", "hospital", "--json", "--png", png.toString());
        assertEquals(0, r.code(), r.err());
        String[] lines = r.out().split("\n");
        assertTrue(lines.length > 10);
        for (String line : lines) {
            assertTrue(line.startsWith("{") && line.endsWith("}"), line);
        }
        assertTrue(lines[lines.length - 1].contains("\"completed\":true"), lines[lines.length - 1]);
        java.awt.image.BufferedImage img = ImageIO.read(png.toFile());
        assertTrue(img.getWidth() > 100);
        // The picture explains itself: under the map (a light grey line across the image) its key and the
        // numbered events, drawn in the markers' purple.
        int mapBottom = -1;
        for (int y = 0; y < img.getHeight() && mapBottom < 0; y++) {
            boolean line = true;
            for (int x = 0; x < img.getWidth() && line; x++) {
                line = (img.getRGB(x, y) & 0xffffff) == 0xc8c8c8;
            }
            mapBottom = line ? y : -1;
        }
        assertTrue(mapBottom > 0 && img.getHeight() > mapBottom + 100, "no key under the map: " + mapBottom);
        int purple = 0;
        for (int y = mapBottom; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y) & 0xffffff;
                int red = rgb >> 16;
                int green = (rgb >> 8) & 0xff;
                int blue = rgb & 0xff;
                purple += red > 100 && blue > 100 && green < 80 ? 1 : 0;
            }
        }
        assertTrue(purple > 500, "the events are not listed under the map (" + purple + " purple pixels)");
    }

    @Test
    void usersOwnScenarioWithAWalkerAndABrake(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("mine.scenario");
        Files.writeString(file, "scenario hospital\n"
                + "world " + KbhHome.worlds().resolve("hospital.world") + "\n"
                + "person visitor speed 0.5 route -6,0 -2,0 loop 1\n"
                + "at 00:00:01 request n01 deliverMedicine p02 nursesRoom \"Female Ward\"\n"
                + "at 00:00:02 start\n"
                + "at 00:00:20 brake \"a visitor stops in front of the robot\"\n"
                + "at 00:00:25 release\n");
        CliRunner r = CliRunner.run("scenario", "--scenario", file.toString());
        assertEquals(0, r.code(), r.out() + r.err());
        assertTrue(r.out().contains("00:00:20    Emergency brake: a visitor stops in front of the robot"), r.out());
        assertTrue(r.out().contains("00:00:25    Brake released: released"), r.out());
        assertTrue(r.out().contains("request 1 (nurse A. Mim: deliverMedicine for p02, nursesRoom -> femaleWard): completed"),
                r.out());
    }

    @Test
    void badScenarioFileNamesFileAndLine(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("bad.scenario");
        Files.writeString(file, "scenario hospital\nat 00:00:xx start\n");
        CliRunner r = CliRunner.run("scenario", "--scenario", file.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("bad.scenario:2: bad time '00:00:xx'"), r.err());
        Files.writeString(file, "scenario hospital\nat 00:00:01 request n01 deliverMedicine p02 nursesRoom\n");
        r = CliRunner.run("scenario", "--scenario", file.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("bad.scenario:2: 'request' takes 5 words"), r.err());
    }

    @Test
    void aRequestForAnUnknownPlaceIsRefusedInTheTimelineAndTheRestIsServed(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("mixed.scenario");
        Files.writeString(file, "scenario hospital\n"
                + "at 00:00:01 request n01 deliverMedicine p02 nursesRoom femaleWard\n"
                + "at 00:00:01 request n01 deliverMedicine p02 kitchen femaleWard\n"
                + "at 00:00:01 request zz9 guidePatient p02 nursesRoom femaleWard\n"
                + "at 00:00:02 start\n");
        CliRunner r = CliRunner.run("scenario", "--scenario", file.toString());
        assertEquals(1, r.code(), "a refused request makes the run exit 1 (README, Exit codes): " + r.err());
        assertTrue(r.out().contains("Request 2 refused: unknown location 'kitchen': the location database has no such"
                + " place"), r.out());
        String report = r.out().substring(r.out().indexOf("Final report:"));
        assertTrue(report.contains("request 2 (nurse A. Mim: deliverMedicine for p02, kitchen -> femaleWard): refused"
                + " (unknown location 'kitchen'"), report);
        // Nobody zz9 is known to the access policy, which the door asks first.
        assertTrue(r.out().contains("zz9 may not request guidePatient for p02: the Policy-Base gives this user no role"),
                r.out());
        assertTrue(r.out().contains("request 1 (nurse A. Mim: deliverMedicine for p02, nursesRoom -> femaleWard): completed"),
                r.out());
    }

    @Test
    void scenarioMistakesAreNamedBeforeTheRun(@TempDir Path dir) throws IOException {
        String[][] cases = {
            {"scenario hospital\nscenario office\nat 1 start\n", "x.scenario:2: a second 'scenario' line"},
            {"scenario hospital\nabsent kim\nat 1 start\n", "x.scenario:2: 'absent kim' names nobody in the user database"},
            {"scenario hospital\nobjects o.P\nat 1 start\n", "x.scenario:2: 'objects' and 'persons' are for a setting of objects"},
            {"scenario office\npersons nobody.csv\nat 1 start\n", "x.scenario:2: the persons file "},
            {"scenario hospital\nat 1 start\nat 2 cancel 1 by\n", "x.scenario:3: write 'cancel ID' (the operator"},
            {"scenario hospital\nat 1 start\nat 2 cancel 1 from n01\n", "x.scenario:3: write 'cancel ID' (the operator"},
            {"scenario hospital\nat 1 start\nat 2 arrive\n", "x.scenario:3: 'arrive' takes 1 word (person_id), found 0"},
            {"scenario hospital\nat 1 start\nat 2 stop now\n", "x.scenario:3: 'stop' takes 0 words"},
            {"scenario office\nat 1 start\nat 2 object 1 Mail kim 0 0\n", "x.scenario:3: the object is entered after"
                + " the last start, at "},
            {"scenario hospital\nat 1 request n01 \"deliverMedicine p02 nursesRoom femaleWard\nat 2 start\n",
                "x.scenario:2: a quote is not closed"},
            {"scenario hospital\ntime-limit 00:10:00\nat 00:20:00 start\n", "comes after the scenario's time limit"},
            {"scenario hospital\nat 1 request n01 deliverMedicine p02 nursesRoom femaleWard\n", "never says 'at hh:mm:ss start'"},
            {"scenario office\nat 1 object -3 Mail kim 0 1\nat 2 start\n", "object id must not be negative"},
            {"scenario office\nat 1 object 0 Mail kim 0 1\nat 2 start\n", "x.scenario:2: object ids are numbered from 1"},
        };
        for (String[] c : cases) {
            Path file = dir.resolve("x.scenario");
            Files.writeString(file, c[0]);
            CliRunner r = CliRunner.run("scenario", "--scenario", file.toString());
            assertEquals(2, r.code(), c[0] + r.out() + r.err());
            assertTrue(r.err().contains(c[1]), c[1] + " in: " + r.err());
        }
    }

    @Test
    void aBadTraceIntervalIsOneLineAndExit2() {
        String[][] cases = {
            {"--json", "--trace-every", "0", "--trace-every takes seconds of simulated time from 0.05 (one physics step)"
                + " to 3600, not '0'"},
            {"--json", "--trace-every", "NaN", "not 'NaN'"},
            {"--json", "--trace-every", "1e6", "not '1e6'"},
            {"--trace-every", "2", "--trace-every sets the interval of --json's pose trace; add --json"},
        };
        for (String[] c : cases) {
            String[] args = new String[c.length + 1];
            args[0] = "scenario";
            args[1] = "hospital";
            System.arraycopy(c, 0, args, 2, c.length - 1);
            CliRunner r = CliRunner.run(args);
            assertEquals(2, r.code(), String.join(" ", args) + r.err());
            assertTrue(r.err().contains(c[c.length - 1]) && r.err().strip().lines().count() == 1, r.err());
            assertEquals("", r.out());
        }
    }
}
