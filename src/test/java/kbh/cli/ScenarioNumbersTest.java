package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Numbers in a scenario are checked when the file is read (issue 15, defect
 * 2): a bad request id once ended the robot's thread and left the run hanging
 * for ever; NaN, a sign or an exponent in a time ran at a wrong time or never
 * ended; a walker with NaN spun the physics for ever.
 */
class ScenarioNumbersTest {
    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "at 00:00:11 cancel abc|cancel takes a request's number",
        "at 00:00:11 cancel 1.5|cancel takes a request's number",
        "at 00:00:11 cancel 99999999999999999999|cancel takes a request's number",
        "at NaN schedule|bad time 'NaN'",
        "at -00:00:05 schedule|bad time '-00:00:05'",
        "at 1e12 schedule|bad time '1e12'",
        "at 9999:00:00 schedule|past 1000:00:00",
        "time-limit Infinity|bad time 'Infinity'",
        "person walker speed NaN route 0,0 1,1|speed must be more than 0",
        "person walker speed 0.5 route 0,0 NaN,1|is not a finite position",
        "person walker speed 1e9 route 0,0 1,1|at most 5.0 m/s",
    })
    void aBadNumberIsNamedWithItsLineAndNothingRuns(String line, String said, @TempDir Path dir) throws Exception {
        Path world = Path.of(System.getProperty("kbh.home", ".")).resolve("worlds/hospital.world").toAbsolutePath();
        Path file = dir.resolve("bad.scenario");
        Files.writeString(file, "scenario hospital\nworld " + world + "\n"
                + "at 00:00:05 request n01 deliverMedicine p02 nursesRoom femaleWard\n" + line + "\nat 00:00:07 start\n");
        CliRunner r = assertTimeoutPreemptively(Duration.ofSeconds(60), () -> CliRunner.run("scenario", "--scenario",
                file.toString()));
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains(file + ":4: ") && r.err().contains(said), r.err());
    }
}
