package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files from other editors read as people meant them (issue 15, defect 11):
 * a byte-order mark before "scenario" or at the top of a world, a # inside a
 * quoted name, and a binary file said in words.
 */
class TextFilesTest {
    private static final Path WORLD = Path.of(System.getProperty("kbh.home", ".")).resolve("worlds/hospital.world")
            .toAbsolutePath();

    @Test
    void aScenarioWithAByteOrderMarkAndAHashInQuotesRuns(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("bom.scenario");
        Files.writeString(f, "\uFEFFscenario hospital\nworld \"" + WORLD + "\"   # the bundled one\n"
                + "at 00:00:05 request n01 deliverMedicine p02 nursesRoom \"Female Ward\" # \"#1\"\n"
                + "at 00:00:07 start\n");
        CliRunner r = CliRunner.run("scenario", "--scenario", f.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("Service #1 completed"), r.out());
    }

    @Test
    void aWorldWithAByteOrderMarkLoads(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("bom.world");
        Files.writeString(f, "\uFEFFposition ( name \"r0\" pose [ 0 0 0 0 ] )\nplace ( name \"a\" pose [ 2 0 0 0 ] )\n");
        CliRunner r = CliRunner.run("world", "places", f.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("a "), r.out());
    }

    @Test
    void aBinaryScenarioIsSaidInWords(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("binary.scenario");
        Files.write(f, new byte[] {(byte) 0xff, (byte) 0xfe, 0, 1, (byte) 0xc3, 0x28});
        CliRunner r = CliRunner.run("scenario", "--scenario", f.toString());
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("it is not UTF-8 text"), r.err());
    }
}
