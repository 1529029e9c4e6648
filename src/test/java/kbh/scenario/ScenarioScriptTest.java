package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The scenario reader's words (issue 15, defect 11: a # inside quotes is part of a name, not a comment). */
class ScenarioScriptTest {
    @Test
    void aHashInsideQuotesIsPartOfTheWord(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("hash.scenario");
        Files.writeString(file, "# a hospital run\nscenario hospital # the setting\n"
                + "at 00:00:05 request n01 deliverMedicine p02 \"Nurses Room #1\" \"Female Ward\" # to ward \"109\n"
                + "at 00:00:06 start\n");
        ScenarioScript s = ScenarioScript.read(file);
        assertEquals("hospital", s.kind());
        ScenarioAction request = s.actions().get(0);
        assertEquals(List.of("n01", "deliverMedicine", "p02", "Nurses Room #1", "Female Ward"), request.args());
        assertEquals(file + ":3", request.where());
    }
}
