package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import kbh.planner.FactsTable.Column;

/**
 * The optional header line of a CSV facts file: the column names, in any order and any
 * case. A first line is taken for a header when at least half of its cells name columns;
 * then it must name each column exactly once.
 */
final class CsvHeader {
    private CsvHeader() {
    }

    /**
     * @param cells the file's first line
     * @param where "file:line", for errors
     * @return where each cell's column goes among the predicate's arguments, or null when the
     *         line is not a header (data from the first line on, in argument order)
     * @throws FactsFileException when the line is a header that lacks, repeats or misnames a column
     */
    static int[] order(List<String> cells, List<Column> columns, String where) {
        int[] order = new int[cells.size()];
        int named = 0;
        for (int i = 0; i < cells.size(); i++) {
            order[i] = indexOf(cells.get(i), columns);
            named += order[i] >= 0 ? 1 : 0;
        }
        if (named == 0 || 2 * named < cells.size()) {
            return null;
        }
        String expected = " (the columns are " + FactsTable.header(columns) + ", in any order)";
        boolean[] seen = new boolean[columns.size()];
        for (int i = 0; i < cells.size(); i++) {
            if (order[i] < 0) {
                throw new FactsFileException(where + ": unknown column '" + cells.get(i).strip() + "' in the header"
                        + expected);
            }
            if (seen[order[i]]) {
                throw new FactsFileException(where + ": column " + columns.get(order[i]).name()
                        + " is named twice in the header");
            }
            seen[order[i]] = true;
        }
        List<String> missing = new ArrayList<>();
        for (int j = 0; j < columns.size(); j++) {
            if (!seen[j]) {
                missing.add(columns.get(j).name());
            }
        }
        if (!missing.isEmpty()) {
            throw new FactsFileException(where + ": the header has no " + (missing.size() == 1 ? "column " : "columns ") + String.join(", ", missing) + expected);
        }
        return order;
    }

    private static int indexOf(String cell, List<Column> columns) {
        String name = cell.strip().toLowerCase(Locale.ROOT);
        for (int j = 0; j < columns.size(); j++) {
            if (columns.get(j).name().toLowerCase(Locale.ROOT).equals(name)) {
                return j;
            }
        }
        return -1;
    }
}
