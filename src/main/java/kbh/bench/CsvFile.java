package kbh.bench;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVPrinter;

/**
 * The CSV files the benchmarks write (planner.csv, sim.csv, api.csv), through Apache Commons
 * CSV: a header line, then one line per row, UTF-8, LF line ends; a cell with a comma or a
 * quote is quoted. The callers format the numbers, so the columns read as they always did.
 */
public final class CsvFile {
    private static final CSVFormat FORMAT = CSVFormat.DEFAULT.builder().setRecordSeparator('\n').get();

    private CsvFile() {
    }

    /** Writes header and rows to file, replacing it. */
    public static void write(Path file, List<String> header, List<List<String>> rows) throws IOException {
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
                CSVPrinter out = new CSVPrinter(w, FORMAT)) {
            out.printRecord(header);
            out.printRecords(rows);
        }
    }
}
