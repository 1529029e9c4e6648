package kbh.planner;

import java.io.IOException;
import java.io.StringReader;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Row;
import kbh.util.TextFiles;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVParser;
import org.apache.commons.csv.CSVRecord;

/**
 * An EDB table written as CSV (a spreadsheet's export), read with Apache Commons CSV: a
 * byte-order mark, quoted cells with commas or {@code ""}, CRLF line ends, blank lines and
 * {@code #} or {@code %} comment lines are accepted; an optional header line names the
 * columns, in any order. Every error names the file and line.
 */
final class CsvFacts {
    private static final CSVFormat FORMAT = CSVFormat.DEFAULT.builder()
            .setCommentMarker('#')
            .setIgnoreEmptyLines(true)
            // so that a quote after a comma and a space still opens a quoted cell: 1, "Mail, big", kim
            .setIgnoreSurroundingSpaces(true)
            .get();

    private CsvFacts() {
    }

    /**
     * @param columns the predicate's columns, in argument order
     * @return the rows, in file order, each value in argument order
     * @throws FactsFileException "file:line: what is wrong"
     */
    static List<Row> read(Path file, List<Column> columns) {
        String text;
        try {
            text = TextFiles.readText(file);
        } catch (TextFiles.NotText e) {
            throw new FactsFileException(file + ":" + e.line() + ": " + e.getMessage());
        } catch (IOException e) {
            throw new FactsFileException(file + ": cannot read (" + TextFiles.why(e) + ")");
        }
        List<Row> rows = new ArrayList<>();
        long lastLine = 0;
        try (CSVParser parser = CSVParser.parse(new StringReader(text), FORMAT)) {
            int[] order = null; // cell i of a line holds argument order[i]; null: the file's order
            boolean first = true;
            for (CSVRecord record : parser) {
                List<String> cells = record.toList();
                long line = startLine(parser.getCurrentLineNumber(), cells);
                lastLine = parser.getCurrentLineNumber();
                String where = file + ":" + line;
                if (isCommentOrBlank(cells)) {
                    continue;
                }
                if (line != parser.getCurrentLineNumber()) {
                    throw new FactsFileException(where + ": a cell runs over more than one line (a quote not closed?)");
                }
                if (first) {
                    first = false;
                    order = CsvHeader.order(cells, columns, where);
                    if (order != null) {
                        continue;
                    }
                }
                rows.add(row(cells, columns, order, where));
            }
        } catch (UncheckedIOException | IOException e) {
            // Commons CSV's only complaint about text already in memory: a quote it cannot match
            throw new FactsFileException(file + ":" + nextContentLine(text, lastLine) + ": a quoted cell is not closed,"
                    + " or text follows its closing quote (write \"\" for a quote inside quotes)");
        }
        return rows;
    }

    private static Row row(List<String> cells, List<Column> columns, int[] order, String where) {
        if (cells.size() != columns.size()) {
            throw new FactsFileException(where + ": expected " + columns.size() + " columns ("
                    + FactsTable.header(columns) + "), found " + cells.size());
        }
        Object[] values = new Object[columns.size()];
        for (int i = 0; i < cells.size(); i++) {
            int arg = order == null ? i : order[i];
            values[arg] = FactsTable.convert(cells.get(i), false, columns.get(arg), where);
        }
        return new Row(Arrays.asList(values), where);
    }

    /**
     * Commons CSV knows only a {@code #} at the very start of a line and only an empty line as
     * empty: Prolog users write {@code %}, some indent, and a line of spaces is blank too.
     */
    private static boolean isCommentOrBlank(List<String> cells) {
        String head = cells.get(0).strip();
        return head.startsWith("#") || head.startsWith("%") || (cells.size() == 1 && head.isEmpty());
    }

    /** @return the line a record began on, from the line it ended on and the line breaks inside its cells */
    private static long startLine(long endLine, List<String> cells) {
        long breaks = 0;
        for (String c : cells) {
            for (int i = 0; i < c.length(); i++) {
                // CR, LF and CRLF each end one line, as Commons CSV counts them
                boolean crlf = c.charAt(i) == '\r' && i + 1 < c.length() && c.charAt(i + 1) == '\n';
                breaks += (c.charAt(i) == '\n' || (c.charAt(i) == '\r' && !crlf)) ? 1 : 0;
            }
        }
        return endLine - breaks;
    }

    /** @return the first line after {@code after} that holds more than spaces: where a record that failed began */
    private static long nextContentLine(String text, long after) {
        List<String> lines = text.lines().toList();
        for (int i = (int) after; i < lines.size(); i++) {
            String l = lines.get(i).strip();
            if (!l.isEmpty() && !l.startsWith("#")) {
                return i + 1;
            }
        }
        return Math.max(1, after);
    }
}
