package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * The Policy-Base's own EDB files, in the thesis's XSB module form
 * (":- export object/5."), are facts files too (issue 15, defect 5): they
 * read with XSB's operators, and plan as the bundled facts do.
 */
class ModuleFormHospitalFactsTest {
    private static final Path PB = Path.of(System.getProperty("kbh.home", ".")).resolve("src/main/prolog");

    @Test
    void theHospitalsOwnFactsFilesPlan() {
        CliRunner r = CliRunner.run("plan", "hospital", "--requests",
                PB.resolve("hospital/service_request_facts.P").toString(), "--users",
                PB.resolve("hospital/user_facts.P").toString());
        assertTrue(r.code() == 0 || r.code() == 1, r.err());
        assertTrue(!r.err().contains("syntax error"), r.err());
        assertTrue(r.out().contains("request"), r.out());
    }
}
