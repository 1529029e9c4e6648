package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** {@code kbh doctor} passes on this machine and names a missing Policy-Base. */
class DoctorCommandTest {
    @Test
    void passesHere() {
        CliRunner r = CliRunner.run("doctor");
        assertEquals(0, r.code(), r.out());
        assertTrue(r.out().contains("ok    SWI-Prolog"), r.out());
        assertTrue(r.out().contains("ok    Policy-Base hospital"), r.out());
        assertTrue(r.out().contains("All checks passed."), r.out());
    }

    @Test
    void failsClearlyWhenThePolicyFolderDoesNotExist() {
        CliRunner r = CliRunner.run("doctor", "--kb", "/no/such/policies");
        assertEquals(3, r.code(), r.out());
        assertTrue(r.out().contains("FAIL  Policy-Base policies"), r.out());
        assertTrue(r.out().contains("policy folder not found: /no/such/policies"), r.out());
    }

    @Test
    void namesWhatAPolicyBaseLacks(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws java.io.IOException {
        java.nio.file.Path kb = kbh.testing.PolicyBaseCopy.without("office", dir,
                java.util.Set.of("delivery_execution_policy.P", "explain_plan.P", "task_procedure_base.P",
                        "access_policy.P", "setting_contract.P", "fleet_policy.P")); // they import from the others
        CliRunner r = CliRunner.run("doctor", "--kb", kb.toString());
        assertEquals(3, r.code(), r.out());
        assertTrue(r.out().contains("lacks 36 predicates (delivery_execution_policy:delivery_visits/1"), r.out());
    }

    @Test
    void namesTheClauseThatCallsAnUndefinedPredicate(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
            throws java.io.IOException {
        java.nio.file.Path kb = kbh.testing.PolicyBaseCopy.of("office", dir);
        MissingPredicateTest.breakRank(kb);
        CliRunner r = CliRunner.run("doctor", "--kb", kb.toString());
        assertEquals(3, r.code(), r.out());
        assertTrue(r.out().contains("senior.P:" + MissingPredicateTest.rankLine(kb)
                + ": error: rank/2 calls senior:not_in_any_module/1"), r.out());
    }

    @Test
    void namesAServiceTheTaskProcedureBaseCannotRun(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
            throws java.io.IOException {
        java.nio.file.Path kb = kbh.testing.PolicyBaseCopy.of("hospital", dir);
        java.nio.file.Path tpb = kb.resolve("task_procedure_base.P");
        java.nio.file.Files.writeString(tpb, java.nio.file.Files.readString(tpb) + "\nservice(cleanRoom).\n");
        CliRunner r = CliRunner.run("doctor", "--kb", kb.toString());
        assertEquals(3, r.code(), r.out());
        assertTrue(r.out().contains("the Task-Procedure Base has no task procedure for cleanRoom"), r.out());
    }

    @Test
    void failsOnWhatKbhCheckCallsAnError(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
            throws java.io.IOException {
        java.nio.file.Path kb = kbh.testing.PolicyBaseCopy.of("hospital", dir);
        kbh.testing.PolicyBaseCopy.edit(kb, "task_procedure_base.P", "service(deliverObject).\n",
                "service(deliverObject).\nsevice(deliverSpecimen).\n");
        CliRunner r = CliRunner.run("doctor", "--kb", kb.toString());
        assertEquals(3, r.code(), r.out());
        assertTrue(r.out().contains("FAIL  Policy-Base hospital"), r.out());
        assertTrue(r.out().contains("sevice/1 is defined here, but nothing reads it: did you mean service/1?"), r.out());
    }

    @Test
    void passesWithTheCountOfKbhChecksWarnings(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
            throws java.io.IOException {
        java.nio.file.Path kb = kbh.testing.PolicyBaseCopy.of("hospital", dir);
        String nurse = "user(n01, 'A. Mim', nurse, 'Senior Nurse', nursesRoom).\n";
        kbh.testing.PolicyBaseCopy.edit(kb, "user_facts.P", nurse,
                nurse + "user(s01, 'B. Oak', senior_nurse, 'Senior Nurse', nursesRoom).\n");
        CliRunner r = CliRunner.run("doctor", "--kb", kb.toString());
        assertEquals(0, r.code(), r.out());
        assertTrue(r.out().contains("ok    Policy-Base hospital"), r.out());
        assertTrue(r.out().contains("18 modules load without errors from " + kb + ", 2 warnings (kbh check --kb " + kb
                + " lists them)"), r.out());
    }
}
