package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code kbh check} names each slip a KBA makes in an edited copy of a bundled folder with its file and line, and
 * passes the bundled folders. Each check runs in a swipl process of its own (no JPL): these tests share no engine.
 */
class CheckCommandTest {
    /** @return the number (from 1) of the first line of the file that holds the text */
    static int lineOf(Path file, String text) throws IOException {
        List<String> lines = Files.readAllLines(file);
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).contains(text)) {
                return i + 1;
            }
        }
        throw new AssertionError(file + " holds no line with '" + text + "'");
    }

    @Test
    void everyBundledFolderPassesWithNoFinding() {
        CliRunner r = CliRunner.run("check");
        assertEquals(ExitCodes.OK, r.code(), r.out() + r.err());
        // the settings, the scalable overlays and the four examples
        assertTrue(r.out().contains("9 folders: 0 errors, 0 warnings"), r.out());
        assertFalse(r.out().contains(": error: ") || r.out().contains(": warning: "), r.out());
    }

    @Test
    void aTypoInAFactNameIsNamedWithTheNameItMeant(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "task_procedure_base.P", "service(deliverObject).\n",
                "service(deliverObject).\nsevice(deliverSpecimen).\n");
        Path file = kb.resolve("task_procedure_base.P");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out() + r.err());
        assertTrue(r.out().contains(file + ":" + lineOf(file, "sevice(") + ": error: sevice/1 is defined here, but"
                + " nothing reads it: did you mean service/1?"), r.out());
        assertTrue(r.out().contains(kb + ": 1 error, 0 warnings (18 modules)"), r.out());
    }

    @Test
    void anIsACycleIsNamedNodeByNode(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "task_procedure_base.P", "is_a(deliverMedicine, deliverObject).\n",
                "is_a(deliverMedicine, deliverObject).\nis_a(deliverObject, deliverMedicine).\n");
        Path file = kb.resolve("task_procedure_base.P");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out());
        assertTrue(r.out().contains(file + ":" + lineOf(file, "is_a(deliverMedicine, deliverObject).")
                + ": error: is_a cycle: deliverMedicine -> deliverObject -> deliverMedicine"), r.out());
    }

    @Test
    void aRankCycleNamesThePeopleAndTheClauseOfTheSecondRank(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "user_priority_policy.P", "% Compare & Find",
                "user_rank(UID, 91):- user(UID,_,nurse,_,_).\n% Compare & Find");
        Path file = kb.resolve("user_priority_policy.P");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out());
        assertTrue(r.out().contains(file + ":" + lineOf(file, "user_rank(UID, 91)") + ": error: priority cycle:"
                + " d01 (doctor) -> n01 (nurse) -> d01 (doctor), each served before the next by prioritized_user/3:"
                + " n01 (nurse) has two ranks, 201 and 91"), r.out());
    }

    @Test
    void anOfficeDesignationWithoutARankIsAWarning(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("office", dir);
        Path file = kb.resolve("person_facts.P");
        Files.writeString(file, Files.readString(file) + "person(joe, 'J. Doe', 'Janitor', 201001, 8410, 'Present').\n");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.OK, r.code(), r.out());
        assertTrue(r.out().contains(file + ":" + lineOf(file, "person(joe") + ": warning: designation 'Janitor' has no"
                + " rank: senior:rank/2 gives none of its people (joe) a rank"), r.out());
    }

    @Test
    void aNewCategoryTheAccessRulesForgetIsNamedWithTheRulesThatNameItsNeighbour(@TempDir Path dir)
            throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        String nurse = "user(n01, 'A. Mim', nurse, 'Senior Nurse', nursesRoom).\n";
        PolicyBaseCopy.edit(kb, "user_facts.P", nurse,
                nurse + "user(s01, 'B. Oak', senior_nurse, 'Senior Nurse', nursesRoom).\n");
        Path users = kb.resolve("user_facts.P");
        Path policy = kb.resolve("service_execution_policy.P");
        String at = users + ":" + lineOf(users, "user(s01");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.OK, r.code(), r.out());
        assertTrue(r.out().contains(at + ": warning: no rule of the access policies names user category senior_nurse"
                + " (s01), while "), r.out());
        assertTrue(r.out().contains("may_cancel/2 (service_execution_policy.P:" + lineOf(policy, "may_cancel(UserId, ReqId) :-")
                + ")"), r.out());
        assertTrue(r.out().contains(" name nurse: its people get none of what these rules give a nurse"), r.out());
        assertTrue(r.out().contains(at + ": warning: user category senior_nurse has no rank"), r.out());
        assertTrue(r.out().contains(kb + ": 0 errors, 2 warnings"), r.out());
    }

    @Test
    void aMissingFullStopIsNamedAtTheClauseThatLacksIt(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        Path file = kb.resolve("task_procedure_base.P");
        int broken = lineOf(file, "is_a(deliverMedicine, deliverObject).");
        PolicyBaseCopy.edit(kb, "task_procedure_base.P", "is_a(deliverMedicine, deliverObject).",
                "is_a(deliverMedicine, deliverObject)");
        int next = lineOf(file, "console_word(guide, guidePatient).");
        assertTrue(next > broken + 2, "comment lines in between, where SWI-Prolog reports it");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out());
        assertTrue(r.out().contains(file + ":" + broken + ": error: syntax error: this clause does not end with '.',"
                + " so the clause on line " + next + " is read as part of it"), r.out());
        assertFalse(r.out().contains("Syntax error"), "the reader's own message names the comment line: " + r.out());
    }

    @Test
    void aServiceWithoutATaskProcedureOrARequesterIsNamedAtItsFact(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        Path file = kb.resolve("task_procedure_base.P");
        Files.writeString(file, Files.readString(file) + "\nservice(cleanRoom).\n");
        PolicyBaseCopy.edit(kb, "service_execution_policy.P", "category_may_request(doctor, Service) :- service(Service).",
                "category_may_request(doctor, Service) :- service(Service), Service \\== cleanRoom.");
        PolicyBaseCopy.edit(kb, "service_execution_policy.P", "category_may_request(nurse, Service) :- service(Service).",
                "category_may_request(nurse, Service) :- service(Service), Service \\== cleanRoom.");
        String at = file + ":" + lineOf(file, "service(cleanRoom).");
        CliRunner r = CliRunner.run("check", "--kb", kb.toString());
        assertEquals(ExitCodes.CHECK_ERRORS, r.code(), r.out());
        assertTrue(r.out().contains(at + ": error: the Task-Procedure Base has no task procedure for cleanRoom"), r.out());
        assertTrue(r.out().contains(at + ": warning: nobody may request cleanRoom"), r.out());
    }

    @Test
    void aFolderThatDoesNotExistIsBadInput() {
        CliRunner r = CliRunner.run("check", "--kb", "/no/such/policies");
        assertEquals(ExitCodes.BAD_INPUT, r.code(), r.out() + r.err());
        assertTrue(r.err().contains("no Policy-Base folder at /no/such/policies"), r.err());
    }
}
