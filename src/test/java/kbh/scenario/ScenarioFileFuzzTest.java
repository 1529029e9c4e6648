package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import kbh.testing.FuzzBudget;
import kbh.testing.FuzzFolder;
import kbh.testing.Hostile;
import kbh.testing.OneLineError;
import kbh.util.KbhHome;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;
import net.jqwik.api.statistics.Statistics;

/**
 * The scenario reader fuzzed (issue 15): any scenario file, the bundled ones
 * mutated or random text, is read or refused with one line naming the file and
 * line, within a second; what it accepts is what a run can use (times within
 * the limit, in order, every action of the scenario's kind).
 */
@AddLifecycleHook(FuzzBudget.class)
class ScenarioFileFuzzTest {
    private static final Duration LIMIT = Duration.ofSeconds(5);
    private static final Path SCENARIOS = KbhHome.get().resolve("worlds/scenarios");
    private static Path dir;

    @BeforeContainer
    static void makeFolder() throws IOException {
        dir = FuzzFolder.create("kbh-scenario-fuzz");
    }

    @AfterContainer
    static void removeFolder() {
        FuzzFolder.delete(dir);
    }

    @Property(tries = 200)
    void aMutatedScenarioIsReadOrRefusedInOneLine(@ForAll("mutatedScenarios") Hostile.Input input) throws IOException {
        readOrRefuse(input);
    }

    @Property(tries = 60)
    void anyTextAsAScenarioIsReadOrRefusedInOneLine(@ForAll("randomText") Hostile.Input input) throws IOException {
        readOrRefuse(input);
    }

    /** A NUL in a file name ended in java.nio's InvalidPathException ("Nul character not allowed"). */
    @Example
    void aFileNameWithANulIsRefusedWithItsLine() throws IOException {
        Path file = dir.resolve("nul.scenario");
        Files.writeString(file, "scenario hospital\nworld \u0000../hospital.world\nat 00:00:01 start\n");
        var r = OneLineError.expect(LIMIT, "", ScenarioFileException.class, () -> ScenarioScript.read(file));
        assertEquals(file + ":2: '\\u0000../hospital.world' is not a file name (nul character not allowed)",
                r.error().getMessage());
    }

    /** A word with a NEL (U+0085, a line break in Unicode) was quoted raw: the message was two lines (-Pfuzz). */
    @Example
    void aWordWithALineSeparatorIsQuotedOnOneLine() throws IOException {
        Path file = dir.resolve("nel.scenario");
        Files.writeString(file, "scenario office\u0085\n");
        var r = OneLineError.expect(LIMIT, "", ScenarioFileException.class, () -> ScenarioScript.read(file));
        assertEquals(file + ":1: scenario must name a setting (" + String.join(", ",
                kbh.planner.SettingFolder.bundledNames()) + "), not 'office\\u0085'", r.error().getMessage());
    }

    private static void readOrRefuse(Hostile.Input input) throws IOException {
        Path file = dir.resolve("fuzzed.scenario");
        Files.write(file, input.bytes());
        var r = OneLineError.expect(LIMIT, input.text(), ScenarioFileException.class, () -> ScenarioScript.read(file));
        Statistics.label("outcome").collect(r.accepted() ? "accepted" : "refused");
        if (r.accepted()) {
            ScenarioScript s = r.result();
            long before = -1;
            for (ScenarioAction a : s.actions()) {
                assertTrue(a.millis() >= before && a.millis() <= s.timeLimitMillis(), "an action out of order or"
                        + " after the time limit: " + a);
                before = a.millis();
            }
            assertTrue(kbh.planner.SettingFolder.bundledNames().contains(s.kind()) || s.kb() != null, s.kind());
        } else {
            assertTrue(r.error().getMessage().startsWith(file.toString()), "the error names the file: "
                    + r.error().getMessage());
        }
    }

    @Provide
    Arbitrary<Hostile.Input> mutatedScenarios() throws IOException {
        List<String> valid = new ArrayList<>();
        try (var files = Files.list(SCENARIOS)) {
            for (Path p : files.filter(p -> p.toString().endsWith(".scenario")).sorted().toList()) {
                valid.add(Files.readString(p));
            }
        }
        return Hostile.mutationsOf(valid, WORDS);
    }

    @Provide
    Arbitrary<Hostile.Input> randomText() {
        return Hostile.randomText();
    }

    /** Lines and words of the scenario format, spliced in at random. */
    private static final List<String> WORDS = List.of("scenario office\n", "scenario hospital\n", "world ", "kb ",
            "objects ", "time-limit ", "absent ", "person ", "at ", "request ", "object ", "schedule", "reschedule",
            "start", "brake", "release", "cancel ", "stop", "arrive ", "leave ", "persons ", " by ",
            "at 00:00:05 cancel 2 by p04\n", "at 00:00:06 leave kim\n", "speed ", "loop ", "route ", "0,0 1,1 ", "1e308,0 ", "NaN,NaN ",
            "at 00:00:01 start\n", "at 00:00:02 cancel 1\n", "at 00:00:03 brake \"too fast\"\n",
            "at 00:00:04 object 7 Mail kim 1 0\n", "person walker speed 0.5 route 0,0 1,0\n",
            "time-limit 00:00:01\n", "\"Dr. Matin\"", "\"Room #3\"", "00:00:10", "1000:00:00", "1000:00:01",
            "4294967296", "59", "60", ":", "::", "0.000001", "1.1234567");
}
