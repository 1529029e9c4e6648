package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code kbh plan}: wording, JSON, exit codes and bad input. */
class PlanCommandTest {
    @Test
    void helpListsTheSubcommands() {
        CliRunner r = CliRunner.run("--help");
        assertEquals(0, r.code());
        for (String sub : new String[] {"plan", "doctor"}) {
            assertTrue(r.out().contains(sub), r.out());
        }
    }

    @Test
    void officeCase2InTheThesisWording() {
        CliRunner r = CliRunner.run("plan", "office", "--case", "2");
        assertEquals(0, r.code(), r.err());
        assertEquals("I am going to process your request with this plan-\nPersons: [ali,lee,kim,park,smith]\n"
                + "Locations: [8406,8408,8410]\nVisits: Room 8406 (ali), Room 8408 (lee, kim), Room 8410 (park, smith)\n",
                r.out());
    }

    @Test
    void case3PrintsTheVisitsItDrivesAndWhyARoomComesTwice() {
        CliRunner r = CliRunner.run("plan", "office", "--case", "3");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("Locations: [8408,8406,8410]\n"
                + "Visits: Room 8408 (lee), Room 8406 (ali), Room 8408 (kim), Room 8410 (park, smith)\n"
                + "Why: Room 8408 is visited twice: the confidential hand-over to lee is made alone"), r.out());
    }

    @Test
    void rejectedRequestExitsOneWithJsonReason() {
        CliRunner r = CliRunner.run("plan", "office", "--case", "1a", "--json");
        assertEquals(1, r.code());
        assertTrue(r.out().startsWith("{\"valid\":false,\"reason\":"), r.out());
        assertTrue(r.out().contains("\"confidential_receivers\":[\"ali\",\"kim\",\"lee\"]"), r.out());
    }

    @Test
    void objectsFromCsv(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("objects.csv");
        Files.writeString(csv, "id,category,receiver,confidential,urgent\n1,Mail,kim,1,0\n2,Fax,park,0,0\n");
        CliRunner r = CliRunner.run("plan", "office", "--objects", csv.toString(), "--json");
        assertEquals(0, r.code(), r.err());
        assertEquals("{\"valid\":true,\"persons\":[\"kim\",\"park\"],\"locations\":[8408,8410],\"visits\":["
                + "{\"room\":8408,\"persons\":[\"kim\"],\"objects\":[1]},{\"room\":8410,\"persons\":[\"park\"],\"objects\":[2]}]}\n",
                r.out());
    }

    @Test
    void malformedObjectsFileExitsTwoNamingFileAndLine(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("objects.csv");
        Files.writeString(csv, "id,category,receiver,confidential,urgent\n1,Mail,kim,maybe,0\n");
        CliRunner r = CliRunner.run("plan", "office", "--objects", csv.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("objects.csv:2: column confidential must be 1 or 0"), r.err());
        Path facts = dir.resolve("objects.P");
        Files.writeString(facts, "object(1,'Mail',kim,1,0).\nobject(2,'Fax' park,0,0).\n");
        r = CliRunner.run("plan", "office", "--objects", facts.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("objects.P:2: syntax error"), r.err());
    }

    @Test
    void aBinaryCsvIsOneLineNamingFileAndLine(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("objects.csv");
        Files.write(csv, new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0});
        CliRunner r = CliRunner.run("plan", "office", "--objects", csv.toString());
        assertEquals(2, r.code());
        assertEquals("kbh: " + csv + ":1: not UTF-8 text (a binary file, or another encoding?)", r.err().strip());
    }

    @Test
    void unknownCaseIsBadUsage() {
        CliRunner r = CliRunner.run("plan", "office", "--case", "9");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("unknown case '9'"), r.err());
    }

    @Test
    void duplicateObjectIdsAreRefusedNamingBothLines(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("objects.csv");
        Files.writeString(csv, "id,category,receiver,confidential,urgent\n1,Mail,kim,0,1\n1,Fax,ali,0,0\n");
        CliRunner r = CliRunner.run("plan", "office", "--objects", csv.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("objects.csv:3: object id 1 is given twice (first at "), r.err());
    }

    @Test
    void anEmptyRequestExitsOne(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("objects.csv");
        Files.writeString(csv, "id,category,receiver,confidential,urgent\n");
        CliRunner r = CliRunner.run("plan", "office", "--objects", csv.toString());
        assertEquals(1, r.code());
        assertTrue(r.out().contains("Nothing to deliver"), r.out());
    }

    @Test
    void aRoomsFileThatOmitsAReceiversRoomIsRefusedNotSilentlyReordered(@TempDir Path dir) throws IOException {
        Path rooms = dir.resolve("rooms.P");
        Files.writeString(rooms, "room(8406).\nroom(8408).\n");
        CliRunner r = CliRunner.run("plan", "office", "--case", "3", "--rooms", rooms.toString());
        assertEquals(1, r.code(), r.out() + r.err());
        assertTrue(r.out().contains("do not list 8410 (the room of park, smith)"), r.out());
    }

    @Test
    void factsFileErrorsNameTheLineAndCsvHeadersMayComeInAnyOrder(@TempDir Path dir) throws IOException {
        Path facts = dir.resolve("objects.P");
        Files.writeString(facts, "object(1,'Mail',kim,0,1).\n\nobject(2,'Mail',kim,0,2).\n");
        CliRunner r = CliRunner.run("plan", "office", "--objects", facts.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("objects.P:3: column urgent must be 1 or 0"), r.err());
        Files.writeString(facts, "object(1,Mail,kim,0,1).\n");
        r = CliRunner.run("plan", "office", "--objects", facts.toString());
        assertTrue(r.err().contains("objects.P:1: column category is a variable"), r.err());
        Files.writeString(facts, "object(-1,'Mail',kim,0,1).\n");
        r = CliRunner.run("plan", "office", "--objects", facts.toString());
        assertTrue(r.err().contains("objects.P:1: column id must not be negative"), r.err());

        Path csv = dir.resolve("objects.csv");
        Files.writeString(csv, "\uFEFFreceiver,id,category,urgent,confidential\nkim,1,Mail,1,0\nali,2,Fax,0,1\n");
        r = CliRunner.run("plan", "office", "--objects", csv.toString(), "--json");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("{\"valid\":true,\"persons\":[\"ali\",\"kim\"],\"locations\":[8406,8408],"), r.out());
    }
}
