package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import kbh.testing.PolicyBaseCopy;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code kbh diff}: the same random request sets planned under two folders, each in a child JVM of its own. The
 * rewritten folders plan as the thesis's; ranking senior nurses above nurses changes the order of the nurses'
 * requests, and the report says so with both folders' explanations; the same seed prints the same report; two
 * contracts, a folder that does not load and a bad number are refused with a sentence.
 */
class DiffCommandTest {
    private static final Path PROLOG = KbhHome.get().resolve("src/main/prolog");
    private static final String SECOND_NURSE = "user(n02, 'F. Noor', nurse, 'Staff Nurse', nursesRoom).\n";

    @TempDir
    Path tmp;

    @Test
    void theScalableFoldersPlanAsTheThesisTextOnAThousandSets() {
        CliRunner office = diff(PROLOG.resolve("office"), PROLOG.resolve("office-scalable"));
        assertEquals(0, office.code(), office.err());
        assertTrue(office.out().contains("1000 sets of objects from seed 1"), office.out());
        assertTrue(office.out().contains("\n0 of 1000 plans differ.\n"), office.out());
        CliRunner hospital = diff(PROLOG.resolve("hospital"), PROLOG.resolve("hospital-scalable"));
        assertEquals(0, hospital.code(), hospital.err());
        assertTrue(hospital.out().contains("\n0 of 1000 plans differ.\n"), hospital.out());
    }

    @Test
    void rankingSeniorNursesAboveNursesChangesTheOrderAndSaysWhy() throws IOException {
        // hospital/ has one nurse: a second one, in both folders, is what a rank between them can reorder.
        Path before = PolicyBaseCopy.of("hospital", tmp.resolve("before"));
        PolicyBaseCopy.edit(before, "user_facts.P", "user(p01,", SECOND_NURSE + "user(p01,");
        Path after = seniorNurse(PolicyBaseCopy.of("hospital", tmp.resolve("after")));
        PolicyBaseCopy.edit(after, "user_facts.P", "user(p01,", SECOND_NURSE + "user(p01,");

        CliRunner r = diff(before, after, "--show", "1");
        assertEquals(ExitCodes.DIFFERENT, r.code(), r.err());
        assertTrue(count(r.out(), "order") > 0, r.out());
        assertEquals(0, count(r.out(), "refusals"), "the senior nurse may do what a nurse may: " + r.out());
        assertTrue(r.out().contains("Difference 1 of " + differing(r.out()) + ": set "), r.out());
        String shown = r.out().substring(r.out().indexOf("Difference 1"), r.out().indexOf("By policy question"));
        assertTrue(shown.contains(", in order"), shown);
        // The nurse's request before the senior nurse's in A (first come, first served), after it in B.
        assertTrue(shown.contains("why A   ") && shown.contains("have the same rank"), shown);
        assertTrue(shown.contains("why B   ") && shown.contains("A. Mim (senior_nurse, rank 151) before F. Noor (nurse,"
                + " rank 201): user priority policy"), shown);
        Matcher plans = Pattern.compile("plan A  serves (.*)\n  plan B  serves (.*)\n").matcher(shown);
        assertTrue(plans.find(), shown);
        assertNotEquals(plans.group(1), plans.group(2));
    }

    @Test
    void theBundledExampleShowsTheNewNurseAsARefusalOfTheHospitalFolder() throws IOException {
        Path example = PROLOG.resolve("examples/hospital-senior-nurse");
        assertEquals(List.of("access_policy.P", "service_execution_policy.P", "task_procedure_base.P", "user_facts.P",
                "user_priority_policy.P"), changedFiles(example), "the overlay's own modules; the rest are hospital/'s");
        CliRunner r = diff(PROLOG.resolve("hospital"), example, "--cases", "300");
        assertEquals(ExitCodes.DIFFERENT, r.code(), r.err());
        assertTrue(count(r.out(), "refusals") > 0, r.out());
        assertTrue(r.out().contains("unknown user 'n02': the user database has no such person"), r.out());
    }

    @Test
    void theSameSeedPrintsTheSameReport() throws IOException {
        Path after = seniorNurse(PolicyBaseCopy.of("hospital", tmp));
        CliRunner first = diff(PROLOG.resolve("hospital"), after, "--cases", "200", "--seed", "-7", "--show", "5");
        CliRunner again = diff(PROLOG.resolve("hospital"), after, "--cases", "200", "--seed", "-7", "--show", "5");
        assertEquals(first.code(), again.code(), first.err() + again.err());
        assertEquals(first.out(), again.out());
        assertTrue(first.out().contains("200 sets of requests from seed -7"), first.out());
        CliRunner other = diff(PROLOG.resolve("hospital"), after, "--cases", "200", "--seed", "8", "--show", "5");
        assertNotEquals(first.out().replace("seed -7", "seed 8"), other.out(), "another seed, other sets");
    }

    @Test
    void twoContractsAreRefusedBeforeAnythingIsPlanned() {
        CliRunner r = diff(PROLOG.resolve("office"), PROLOG.resolve("hospital"));
        assertEquals(ExitCodes.BAD_INPUT, r.code());
        assertEquals(List.of("kbh: the two folders follow different planning contracts: A (" + PROLOG.resolve("office")
                + ") plans objects, B (" + PROLOG.resolve("hospital") + ") plans requests (kbh_setting.P,"
                + " planning_contract/1); kbh diff compares two Policy-Bases of one contract"), r.err().lines().toList());
        assertEquals("", r.out());
    }

    @Test
    void aFolderThatDoesNotLoadIsNamedWithItsFileAndLine() throws IOException {
        Path broken = PolicyBaseCopy.of("hospital", tmp);
        PolicyBaseCopy.edit(broken, "user_facts.P", "user(p04, 'D. Roy', patient,", "user(p04, 'D. Roy' patient,");
        long line = Files.readAllLines(broken.resolve("user_facts.P")).indexOf(
                "user(p04, 'D. Roy' patient, 'Regular Patient', maleWard).") + 1;
        CliRunner r = diff(PROLOG.resolve("hospital"), broken);
        assertEquals(ExitCodes.BAD_INPUT, r.code(), r.out());
        assertTrue(r.err().startsWith("kbh: folder B (" + broken + "): the Policy-Base in "), r.err());
        assertTrue(r.err().contains("user_facts.P:" + line + ": error: "), r.err());
        assertFalse(r.err().contains("Exception"), r.err());
    }

    @Test
    void everyNumberIsChecked() {
        Path h = PROLOG.resolve("hospital");
        for (String[] bad : new String[][] {
            {"--cases", "0", "--cases must be from 1 to 100000, not 0"},
            {"--cases", "100001", "--cases must be from 1 to 100000, not 100001"},
            {"--show", "-1", "--show must be 0 or more, not -1"},
            {"--time-limit", "0", "--time-limit must be from 1 to 3600000 ms (an hour), not 0"},
            {"--seed", "1.5", "Invalid value for option '--seed': '1.5' is not a long"}}) {
            CliRunner r = CliRunner.run("diff", "--kb", h.toString(), "--kb", h.toString(), bad[0], bad[1]);
            assertEquals(ExitCodes.BAD_INPUT, r.code(), bad[0]);
            assertEquals(List.of("kbh: " + bad[2] + "; see 'kbh diff --help' for how to use it"),
                    r.err().lines().toList());
        }
        CliRunner once = CliRunner.run("diff", "--kb", h.toString());
        assertEquals(ExitCodes.BAD_INPUT, once.code());
        assertTrue(once.err().startsWith("kbh: give --kb twice, the two folders to compare"), once.err());
    }

    private static CliRunner diff(Path a, Path b, String... more) {
        List<String> args = new ArrayList<>(List.of("diff", "--kb", a.toString(), "--kb", b.toString()));
        args.addAll(List.of(more));
        return CliRunner.run(args.toArray(String[]::new));
    }

    /**
     * Edits a copy of hospital/ as a KBA would to rank senior nurses between doctors and nurses: n01 becomes a
     * senior_nurse, who ranks 151 and may request, be requested for, cancel and run the ward as a nurse does.
     */
    private static Path seniorNurse(Path kb) throws IOException {
        PolicyBaseCopy.edit(kb, "user_facts.P", "user(n01, 'A. Mim', nurse,", "user(n01, 'A. Mim', senior_nurse,");
        PolicyBaseCopy.edit(kb, "user_priority_policy.P", "user_rank(UID, 201):-",
                "user_rank(UID, 151):- user(UID,_,Type,_,_), Type == senior_nurse.\nuser_rank(UID, 201):-");
        PolicyBaseCopy.edit(kb, "service_execution_policy.P", "category_may_request(nurse,",
                "category_may_request(senior_nurse, Service) :- service(Service).\ncategory_may_request(nurse,");
        PolicyBaseCopy.edit(kb, "service_execution_policy.P", "Category == nurse", "Category == senior_nurse ;"
                + " Category == nurse");
        PolicyBaseCopy.edit(kb, "task_procedure_base.P", "requested_for(deliverObject, nurse).",
                "requested_for(deliverObject, senior_nurse).\nrequested_for(deliverObject, nurse).");
        PolicyBaseCopy.edit(kb, "access_policy.P", "staff(nurse).", "staff(senior_nurse).\nstaff(nurse).");
        return kb;
    }

    /** @return the modules an overlay holds of its own (the rest are its base's), by name */
    private static List<String> changedFiles(Path overlay) {
        List<String> out = new ArrayList<>();
        for (Path f : kbh.planner.PolicyFiles.modules(overlay)) {
            if (f.getParent().equals(overlay)) {
                out.add(f.getFileName().toString());
            }
        }
        return out;
    }

    /** @return the count the report gives a policy question ("  order     12  ..."), or -1 when it gives none */
    private static int count(String report, String question) {
        Matcher m = Pattern.compile("\n  " + question + " +(\\d+)  ").matcher(report);
        return m.find() ? Integer.parseInt(m.group(1)) : -1;
    }

    private static String differing(String report) {
        Matcher m = Pattern.compile("\n(\\d+) of \\d+ plans differ\\.").matcher(report);
        assertTrue(m.find(), report);
        return m.group(1);
    }
}
