package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The bundled office Policy-Base does not use the memory: three rounds with kim absent leave the fourth round's
 * order as the thesis's policy gives it (a class of its own: one Policy-Base per JVM).
 */
class BundledOfficeIgnoresMemoryTest {
    private static final String KIM_FIRST = "Service plan generated: visits Room 8408 (kim), Room 8410 (park)";

    @TempDir
    Path dir;

    @Test
    void theBundledOfficeIgnoresTheMemory() throws Exception {
        Path memory = dir.resolve("bundled.sqlite");
        Path scenario = dir.resolve("bundled-kim-away.scenario");
        String away = Files.readString(KbhHome.worlds().resolve("scenarios/office-learns-absence-kim-away.scenario"))
                .replaceAll("(?m)^kb .*$", "").replace("world ../office.world", "world "
                        + KbhHome.worlds().resolve("office.world"));
        Files.writeString(scenario, away);
        for (int i = 0; i < 3; i++) {
            CliRunner.run("scenario", "--scenario", scenario.toString(), "--memory", memory.toString());
        }
        try (kbh.memory.LongTermMemory ltm = kbh.memory.LongTermMemory.open(memory)) {
            assertTrue(ltm.absenceRates().contains(new kbh.memory.Recall.AbsenceRate("kim", 0, 1.0, 3)),
                    "the memory holds kim's three absences");
        }
        Path present = dir.resolve("bundled.scenario");
        Files.writeString(present, away.replace("absent kim", ""));
        CliRunner r = CliRunner.run("scenario", "--scenario", present.toString(), "--memory", memory.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains(KIM_FIRST), r.out());
    }
}
