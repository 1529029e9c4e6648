package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import kbh.util.KbhHome;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code kbh plan office --case 1a|1b|2|3} prints exactly the same with {@code --kb
 * src/main/prolog/office-scalable} as with the bundled office/: the expected text is the default's, from a
 * child JVM (this JVM holds office-scalable; one Policy-Base per JVM).
 */
class ScalablePlanCasesTest {
    @TempDir
    Path scratch;

    @ParameterizedTest(name = "case {0} {1}")
    @CsvSource({"1a, text", "1b, text", "2, text", "3, text", "1a, --json", "1b, --json", "2, --json", "3, --json"})
    void sameOutputAsTheBundledOffice(String officeCase, String format) throws Exception {
        String[] args = format.equals("text") ? new String[] {"plan", "office", "--case", officeCase}
                : new String[] {"plan", "office", "--case", officeCase, format};
        CliProcess office = CliProcess.run(scratch, 60, args);
        String[] withKb = new String[args.length + 2];
        System.arraycopy(args, 0, withKb, 0, args.length);
        withKb[args.length] = "--kb";
        withKb[args.length + 1] = KbhHome.policyBase("office-scalable").toString();
        CliRunner scalable = CliRunner.run(withKb);
        assertEquals(office.out(), scalable.out(), "stdout of case " + officeCase);
        assertEquals(office.err(), scalable.err(), "stderr of case " + officeCase);
        assertEquals(office.code(), scalable.code(), "exit code of case " + officeCase);
    }

    @Test
    void case2InTheThesisWording() {
        CliRunner r = CliRunner.run("plan", "office", "--case", "2", "--kb",
                KbhHome.policyBase("office-scalable").toString());
        assertEquals(0, r.code(), r.err());
        assertEquals("I am going to process your request with this plan-\nPersons: [ali,lee,kim,park,smith]\n"
                + "Locations: [8406,8408,8410]\nVisits: Room 8406 (ali), Room 8408 (lee, kim), Room 8410 (park, smith)\n",
                r.out());
    }
}
