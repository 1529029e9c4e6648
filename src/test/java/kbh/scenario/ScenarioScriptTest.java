package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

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

    @Test
    void anOfficeScenarioMayBrakeCancelStopChangeAttendanceAndStartMoreThanOnce(@TempDir Path dir) throws Exception {
        Path staff = Files.writeString(dir.resolve("staff.csv"), "id,name,designation,start_date,room,attendance\n");
        Path file = dir.resolve("office.scenario");
        Files.writeString(file, "scenario office\npersons staff.csv\nat 1 object 1 Mail kim 0 0\nat 2 start\n"
                + "at 3 brake\nat 4 release\nat 5 cancel 1\nat 6 cancel 1 by secretary\nat 7 leave kim\n"
                + "at 8 arrive kim\nat 9 stop\nat 10 object 2 Mail lee 0 0\nat 11 start\n");
        ScenarioScript s = ScenarioScript.read(file);
        assertEquals(staff, s.persons());
        assertEquals(List.of("object", "start", "brake", "release", "cancel", "cancel", "leave", "arrive", "stop",
                "object", "start"), s.actions().stream().map(ScenarioAction::verb).toList());
        assertEquals(List.of("1", "by", "secretary"), s.actions().get(5).args());
    }

    @Test
    void aScenarioForOneSettingWithAnotherSettingsFolderIsRefused(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("x.scenario"), "scenario office\nkb "
                + kbh.util.KbhHome.policyBase("hospital") + "\nat 1 start\n");
        ScenarioFileException e = assertThrows(ScenarioFileException.class,
                () -> ScenarioScript.read(file));
        assertTrue(e.getMessage().contains("the scenario is for 'office', but the kb folder")
                && e.getMessage().contains("is the setting 'hospital'"), e.getMessage());
    }

    @Test
    void theWordsOfTheNewLinesAreChecked(@TempDir Path dir) throws Exception {
        Files.writeString(dir.resolve("a.csv"), "id,name,designation,start_date,room,attendance\n");
        String[][] cases = {
            {"scenario office\nat 1 request n01 provideInfo p03 a b\nat 2 start\n",
                ":2: 'request' is not an action of the office scenario, whose Policy-Base plans objects (its actions:"
                    + " object, start, why, brake, release, cancel, stop, arrive, leave, received)"},
            {"scenario hospital\nat 1 object 1 Mail kim 0 0\nat 2 start\n", ":2: 'object' is not an action of the"
                + " hospital scenario"},
            {"scenario hospital\nat 1 start\nat 2 cancel 1 by n01 now\n", ":3: write 'cancel ID' (the operator"
                + " withdraws it) or 'cancel ID by USER' (the user asks; the Policy-Base's may_cancel/2 decides),"
                + " found 4 word(s) after cancel"},
            {"scenario hospital\nat 1 start\nat 2 cancel 0 by n01\n", ":3: cancel takes a request's number"
                + " (1, 2, ...), not '0'"},
            {"scenario hospital\nat 1 start\nat 2 leave\n", ":3: 'leave' takes 1 word (person_id), found 0"},
            {"scenario office\npersons nobody.csv\nat 1 start\n", ":2: the persons file "},
            {"scenario office\npersons a.csv\npersons b.csv\nat 1 start\n", ":3: a second 'persons' line"},
            {"scenario hospital\npersons a.csv\nat 1 start\n", ":2: 'objects' and 'persons' are for a setting of"
                + " objects"},
            {"scenario office\nat 1 start\nat 3 object 1 Mail kim 0 0\nat 2 start\n", ":3: the object is entered"
                + " after the last start, at "},
        };
        for (String[] c : cases) {
            Path file = dir.resolve("x.scenario");
            Files.writeString(file, c[0]);
            ScenarioFileException e = assertThrows(ScenarioFileException.class, () -> ScenarioScript.read(file), c[0]);
            assertTrue(e.getMessage().startsWith(file + c[1].substring(0, c[1].indexOf(' ')))
                    && e.getMessage().contains(c[1].substring(c[1].indexOf(' ') + 1)), c[1] + " in: " + e.getMessage());
        }
    }
}
