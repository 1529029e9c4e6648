package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * hospital-scalable/ answers as hospital/ (the thesis's text) on 1,000 random hospitals with many ties and
 * refusals: src/test/prolog/hospital_differential.pl loads one folder per swipl process (the folders have the
 * same module names), generates the same hospitals from one seed in each, and prints every answer KBH asks
 * for (the order, the plan in ids and names, each refused request with its reason and text, the requesters,
 * the explanation, the priority sort on shuffled input, location ids both ways); the outputs must be equal
 * line for line. The reference is the default folder itself, run by the same SWI-Prolog, not the Java floor
 * (kbh.bench.HospitalFloorPlanner): the floor knows only valid requests, and the refusals are half of what
 * is compared here.
 */
class HospitalScalableDifferentialTest {
    private static final int HOSPITALS = 1000;
    private static final long SEED = 16;
    /** 4 lines of facts and 13 answers per hospital. */
    private static final int LINES_PER_HOSPITAL = 17;

    @TempDir
    Path tmp;

    @Test
    void sameAnswersAsTheThesisText() throws Exception {
        Process hospital = driver("hospital", tmp.resolve("hospital.txt"));
        Process scalable = driver("hospital-scalable", tmp.resolve("hospital-scalable.txt"));
        finish(hospital, "hospital");
        finish(scalable, "hospital-scalable");
        List<String> expected = Files.readAllLines(tmp.resolve("hospital.txt"), StandardCharsets.UTF_8);
        List<String> actual = Files.readAllLines(tmp.resolve("hospital-scalable.txt"), StandardCharsets.UTF_8);
        assertEquals(HOSPITALS * LINES_PER_HOSPITAL, expected.size(), "lines from hospital/");
        for (int i = 0; i < expected.size(); i++) {
            if (i >= actual.size() || !expected.get(i).equals(actual.get(i))) {
                fail("hospital-scalable differs at line " + (i + 1) + ":\n hospital/:          " + expected.get(i)
                        + "\n hospital-scalable/: " + (i < actual.size() ? actual.get(i) : "(nothing)"));
            }
        }
        assertEquals(expected.size(), actual.size());
        // the hospitals reach what the rewrite changed: long orders, ties, ids used twice, every refusal
        assertEquals(0, count(expected, "raised("), "no goal raised an error");
        assertTrue(count(expected, Pattern.compile("sorted_service_request = \\[\\[(\\d+,){4,}")) >= 300,
                "hospitals with at least 5 requests planned");
        assertTrue(count(expected, Pattern.compile("ties = \\[([3-9]|\\d\\d+)\\]")) >= 200,
                "hospitals with at least 3 neighbours of one rank among the sorted requesters");
        assertTrue(count(expected, Pattern.compile("ids used twice [1-9]")) >= 50, "request ids used twice");
        assertTrue(count(expected, Pattern.compile("missing places \\[\\w")) >= 50, "a place not in location/1");
        for (String reason : List.of("unknown_user", "unranked_user", "unknown_location", "same_place",
                "unknown_service", "not_allowed", "not_for")) {
            long n = expected.stream().filter(l -> l.contains(": invalid_request = ") && l.contains(reason + "("))
                    .count();
            assertTrue(n >= 300, reason + " in " + n + " hospitals");
        }
    }

    private Process driver(String folder, Path out) throws IOException {
        Path home = KbhHome.get();
        return new ProcessBuilder("swipl", home.resolve("src/test/prolog/hospital_differential.pl").toString(),
                home.resolve("src/main/prolog").resolve(folder).toString(), Long.toString(SEED),
                Integer.toString(HOSPITALS))
                .redirectOutput(out.toFile()).redirectError(tmp.resolve(folder + ".err").toFile()).start();
    }

    private void finish(Process p, String folder) throws Exception {
        if (!p.waitFor(120, TimeUnit.SECONDS)) {
            p.destroyForcibly().waitFor();
            fail("the differential driver on " + folder + " ran past 120 s");
        }
        assertEquals(0, p.exitValue(), folder + ": " + Files.readString(tmp.resolve(folder + ".err")));
    }

    private static long count(List<String> lines, String part) {
        return lines.stream().filter(l -> l.contains(part)).count();
    }

    private static long count(List<String> lines, Pattern part) {
        return lines.stream().map(part::matcher).filter(Matcher::find).count();
    }
}
