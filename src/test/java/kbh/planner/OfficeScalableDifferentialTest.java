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
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * office-scalable/ answers as office/ (the thesis's text) on 1,000 random knowledge bases with many ties:
 * src/test/prolog/office_differential.pl loads one folder per swipl process (the folders have the same module
 * names), generates the same knowledge bases from one seed in each, and prints every answer KBH asks for
 * (the delivery list, rooms, visits, notes, refusals, explanations, and the two sorts on shuffled input);
 * the outputs must be equal line for line.
 */
class OfficeScalableDifferentialTest {
    private static final int KBS = 1000;
    private static final long SEED = 16;

    @TempDir
    Path tmp;

    @Test
    void sameAnswersAsTheThesisText() throws Exception {
        Process office = driver("office", tmp.resolve("office.txt"));
        Process scalable = driver("office-scalable", tmp.resolve("office-scalable.txt"));
        finish(office, "office");
        finish(scalable, "office-scalable");
        List<String> expected = Files.readAllLines(tmp.resolve("office.txt"), StandardCharsets.UTF_8);
        List<String> actual = Files.readAllLines(tmp.resolve("office-scalable.txt"), StandardCharsets.UTF_8);
        // 3 lines of facts and 18 answers per knowledge base
        assertEquals(KBS * 21, expected.size(), "lines from office/");
        for (int i = 0; i < expected.size(); i++) {
            if (i >= actual.size() || !expected.get(i).equals(actual.get(i))) {
                fail("office-scalable differs at line " + (i + 1) + ":\n office/:          " + expected.get(i)
                        + "\n office-scalable/: " + (i < actual.size() ? actual.get(i) : "(nothing)"));
            }
        }
        assertEquals(expected.size(), actual.size());
        // the knowledge bases reach every branch: valid and invalid requests, plans, refusals of each kind
        assertTrue(count(expected, "confid_delivery = ['Valid']") >= 500, "valid requests");
        assertTrue(count(expected, "confid_delivery = ['Invalid']") >= 50, "invalid requests");
        assertTrue(count(expected, "plan_refusal = []") >= 150, "plannable requests");
        for (String refusal : List.of("too_many_confidential", "unknown_receivers", "unlisted_rooms",
                "unranked_receivers", "nothing_to_deliver")) {
            assertTrue(count(expected, "plan_refusal = [" + refusal) >= 10, refusal);
        }
        assertTrue(count(expected, "is visited") >= 100, "plans that visit a room twice");
    }

    private Process driver(String folder, Path out) throws IOException {
        Path home = KbhHome.get();
        return new ProcessBuilder("swipl", home.resolve("src/test/prolog/office_differential.pl").toString(),
                home.resolve("src/main/prolog").resolve(folder).toString(), Long.toString(SEED), Integer.toString(KBS))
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
}
