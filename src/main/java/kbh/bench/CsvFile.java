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

    /** As {@link #write}, for a benchmark's result file: a failure to write it ends the run, naming the file. */
    public static void writeResults(Path file, List<String> header, List<List<String>> rows) {
        try {
            write(file, header, rows);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException("cannot write " + file, e);
        }
    }

    /** Deletes a scratch folder and what is in it; a folder left behind is harmless, so failures are ignored. */
    static void deleteTree(Path dir) {
        if (dir == null) {
            return;
        }
        try (java.util.stream.Stream<Path> s = Files.walk(dir)) {
            s.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // a temp folder left behind is harmless
        }
    }
}
