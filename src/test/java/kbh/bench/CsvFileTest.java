package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The benchmarks' CSV files: LF line ends, plain cells as they are, a cell with a comma or a quote quoted. */
class CsvFileTest {
    @Test
    void plainCellsStayPlainAndOddOnesAreQuoted(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("x.csv");
        CsvFile.write(f, List.of("what", "value"), List.of(List.of("hospital.world tour", "0.0501"),
                List.of("a, b", "say \"hi\"")));
        assertEquals("what,value\nhospital.world tour,0.0501\n\"a, b\",\"say \"\"hi\"\"\"\n", Files.readString(f));
    }
}
