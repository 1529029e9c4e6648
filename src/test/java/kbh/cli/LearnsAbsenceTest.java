package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The example Policy-Base that learns from experience (examples/office-learns-absence): three rounds with kim
 * absent, remembered in a memory file, change the fourth round's order, and why names the experience.
 */
class LearnsAbsenceTest {
    private static final String KIM_FIRST = "Service plan generated: visits Room 8408 (kim), Room 8410 (park)";
    private static final String KIM_LAST = "Service plan generated: visits Room 8410 (park), Room 8408 (kim)";

    @TempDir
    Path dir;

    private static CliRunner round(String scenario, Path memory) {
        Path file = KbhHome.worlds().resolve("scenarios/" + scenario + ".scenario");
        CliRunner r = memory == null ? CliRunner.run("scenario", "--scenario", file.toString())
                : CliRunner.run("scenario", "--scenario", file.toString(), "--memory", memory.toString());
        assertTrue(r.code() == 0 || r.code() == 1, r.err()); // a round with kim away fails her delivery: exit 1
        return r;
    }

    @Test
    void threeRoundsWithKimAbsentPutHerLastInTheFourthAndWhySaysSo() throws Exception {
        assertTrue(round("office-learns-absence", null).out().contains(KIM_FIRST), "nothing remembered: nearest first");
        Path memory = dir.resolve("office.sqlite");
        for (int i = 1; i <= 3; i++) {
            CliRunner away = round("office-learns-absence-kim-away", memory);
            assertTrue(away.out().contains("Could not deliver object 1 (regular) to kim: kim is not present"),
                    away.out());
        }
        Path copy = dir.resolve("copy.sqlite");
        Files.copy(memory, copy);
        CliRunner fourth = round("office-learns-absence", memory);
        assertEquals(0, fourth.code(), fourth.out());
        assertTrue(fourth.out().contains(KIM_LAST), fourth.out());
        assertTrue(fourth.out().contains("Why: X. Park before B. Kim: kim was absent in 3 of the last 3 rounds"),
                fourth.out());
        assertTrue(fourth.out().contains("Delivered object 1 (Mail, regular) to kim"), fourth.out());
        // Park's room is not the nearest: the why line says of whom it is the nearest.
        assertTrue(fourth.out().contains("Why: X. Park first: regular object, room 8410 is the nearest remaining from"
                + " secretaryDesk of the receivers not mostly absent lately"), fourth.out());
        // The same memory gives the same run.
        assertEquals(fourth.out(), round("office-learns-absence", copy).out());
    }
}
