package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;
import kbh.cli.Kbh;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** {@code kbh bench calls} on a few calls: every part gets a figure, the floor's ratio is 1 (no timing is asserted). */
class CallsBenchSmokeTest {
    @Test
    void timesEveryPartAgainstTheHandOff() {
        CommandLine cl = Kbh.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        assertEquals(0, cl.execute("bench", "calls", "--calls", "20", "--rounds", "3"), out.toString());
        List<String> rows = out.toString().lines().toList();
        assertEquals(10, rows.size(), out.toString());
        assertTrue(rows.get(2).startsWith("hand-off to the Prolog thread and back (the floor)"), rows.get(2));
        assertTrue(rows.get(2).endsWith(" 1.00"), rows.get(2));
        for (String row : rows.subList(2, rows.size())) {
            String[] f = row.trim().split(" +");
            assertTrue(Double.parseDouble(f[f.length - 2]) >= 0, row);
        }
        assertEquals(2, cl.execute("bench", "calls", "--calls", "0"));
    }
}
