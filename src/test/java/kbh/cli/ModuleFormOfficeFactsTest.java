package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * The Policy-Base's own EDB files, in the thesis's XSB module form
 * (":- export object/5."), are facts files too (issue 15, defect 5): they
 * read with XSB's operators, and plan as the bundled facts do (one Policy-Base
 * per JVM: the hospital's are in ModuleFormHospitalFactsTest).
 */
class ModuleFormOfficeFactsTest {
    private static final Path PB = Path.of(System.getProperty("kbh.home", ".")).resolve("src/main/prolog");

    @Test
    void theOfficesOwnFactsFilesPlan() {
        CliRunner r = CliRunner.run("plan", "office", "--objects", PB.resolve("office/object_facts.P").toString(),
                "--persons", PB.resolve("office/person_facts.P").toString(), "--rooms",
                PB.resolve("office/room_facts.P").toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("Persons: [ali,kim,park]"), r.out());
    }
}
