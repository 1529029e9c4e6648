package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.cli.Kbh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code kbh bench memory} runs on a small budget (no timing is asserted; the learned ETA beats the straight line). */
class MemoryBenchSmokeTest {
    @Test
    void learnsFromOneRunAndTimesRecall(@TempDir Path dir) throws IOException {
        CommandLine cl = Kbh.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        int code = cl.execute("bench", "memory", "--quick", "--after", "1", "--test-runs", "1", "--experiences", "200",
                "--out", dir.toString());
        assertEquals(0, code, out.toString());
        List<String> rows = Files.readAllLines(dir.resolve("memory.csv"));
        assertEquals(4, rows.size(), String.join("\n", rows));
        assertEquals("measure,n,value,straight_line_or_p95,samples", rows.get(0));
        String[] eta = rows.get(1).split(",");
        assertEquals("eta_error_after_runs", eta[0]);
        assertTrue(Double.parseDouble(eta[2]) < Double.parseDouble(eta[3]),
                "one remembered run already beats the straight line: " + rows.get(1));
        assertTrue(rows.get(2).startsWith("recall_ms,200,"), rows.get(2));
    }
}
