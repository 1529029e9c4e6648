package kbh.planner;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.jpl7.Term;

/**
 * Reads an EDB facts file that a knowledge-base administrator supplies, either
 * as Prolog facts ({@code object(1,'Mail',ali,1,0).}) or as CSV with the same
 * columns, and checks every value against the predicate's column types.
 */
public final class FactsTable {
    /** The type of one column of an EDB predicate. */
    public enum Type { INT, NATURAL, ATOM, FLAG }

    /** One column: its name (CSV header) and type. */
    public record Column(String name, Type type) {
    }

    /** One row, with where it came from for error messages. */
    public record Row(List<Object> values, String where) {
        /** @return column i as text */
        public String text(int i) {
            return values.get(i).toString();
        }

        /** @return column i as a number */
        public long number(int i) {
            return (Long) values.get(i);
        }
    }

    private FactsTable() {
    }

    /**
     * @param file a {@code .P}/{@code .pl} facts file or a {@code .csv} file
     * @param functor the predicate name expected in a facts file
     * @param columns the predicate's columns, in argument order
     * @return the rows, in file order
     * @throws FactsFileException naming file, line or fact, and what is wrong
     */
    public static List<Row> read(Path file, String functor, List<Column> columns) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".csv") ? readCsv(file, columns) : readFacts(file, functor, columns);
    }

    /**
     * Refuses rows whose key column repeats: two objects or two people with one id would be
     * served or counted as one.
     *
     * @return the rows unchanged
     * @throws FactsFileException naming both places
     */
    public static List<Row> requireUniqueKey(List<Row> rows, int column, String what) {
        java.util.Map<String, Row> seen = new java.util.HashMap<>();
        for (Row r : rows) {
            Row before = seen.putIfAbsent(r.text(column), r);
            if (before != null) {
                throw new FactsFileException(r.where() + ": " + what + " " + r.text(column)
                        + " is given twice (first at " + before.where() + "); every " + what + " must be unique");
            }
        }
        return rows;
    }

    private static List<Row> readFacts(Path file, String functor, List<Column> columns) {
        List<Row> rows = new ArrayList<>();
        for (Term pair : KBPlanner.readFactsWithLines(file)) {
            Term t = pair.arg(1);
            String where = file + ":" + pair.arg(2).intValue();
            if (!t.isCompound() || !t.name().equals(functor) || t.arity() != columns.size()) {
                throw new FactsFileException(where + ": expected " + functor + "/" + columns.size()
                        + " facts (" + header(columns) + ")");
            }
            List<Object> values = new ArrayList<>();
            for (int i = 0; i < columns.size(); i++) {
                if (t.arg(i + 1).isVariable()) {
                    throw new FactsFileException(where + ": column " + columns.get(i).name() + " is a variable ("
                            + t.arg(i + 1) + "); write names in lower case or quote them, e.g. 'Mail'");
                }
                values.add(convert(Terms.text(t.arg(i + 1)), t.arg(i + 1).isInteger(), columns.get(i), where));
            }
            rows.add(new Row(values, where));
        }
        return rows;
    }

    private static List<Row> readCsv(Path file, List<Column> columns) {
        List<String> lines;
        try {
            lines = kbh.util.TextFiles.lines(file);
        } catch (IOException e) {
            throw new FactsFileException(file + ": cannot read (" + kbh.util.TextFiles.why(e) + ")");
        }
        List<Row> rows = new ArrayList<>();
        int[] order = null; // column i of the file holds predicate argument order[i]
        for (int n = 0; n < lines.size(); n++) {
            String line = lines.get(n).replace("\uFEFF", "").strip(); // spreadsheets start files with a BOM
            if (line.isEmpty() || line.startsWith("#") || line.startsWith("%")) {
                continue;
            }
            List<String> cells = splitCsv(line);
            String where = file + ":" + (n + 1);
            if (rows.isEmpty() && order == null && headerOrder(cells, columns) != null) {
                order = headerOrder(cells, columns);
                continue;
            }
            if (cells.size() != columns.size()) {
                throw new FactsFileException(where + ": expected " + columns.size() + " columns ("
                        + header(columns) + "), found " + cells.size());
            }
            Object[] values = new Object[columns.size()];
            for (int i = 0; i < columns.size(); i++) {
                int arg = order == null ? i : order[i];
                values[arg] = convert(cells.get(i), false, columns.get(arg), where);
            }
            rows.add(new Row(java.util.Arrays.asList(values), where));
        }
        return rows;
    }

    private static Object convert(String raw, boolean isInteger, Column c, String where) {
        String v = raw.strip();
        switch (c.type()) {
            case INT:
            case NATURAL:
                long n;
                try {
                    n = Long.parseLong(v);
                } catch (NumberFormatException e) {
                    throw new FactsFileException(where + ": column " + c.name() + " must be a whole number, got '" + v + "'");
                }
                if (c.type() == Type.NATURAL && n < 0) {
                    throw new FactsFileException(where + ": column " + c.name() + " must not be negative, got " + n);
                }
                return n;
            case FLAG:
                if (v.equals("1") || v.equalsIgnoreCase("yes") || v.equalsIgnoreCase("true")) {
                    return 1L;
                }
                if (v.equals("0") || v.equalsIgnoreCase("no") || v.equalsIgnoreCase("false")) {
                    return 0L;
                }
                throw new FactsFileException(where + ": column " + c.name() + " must be 1 or 0 (yes/no), got '" + v + "'");
            default:
                if (v.isEmpty()) {
                    throw new FactsFileException(where + ": column " + c.name() + " is empty");
                }
                return v;
        }
    }

    /** @return where each header cell's column goes, when the cells are the column names in any order; else null */
    private static int[] headerOrder(List<String> cells, List<Column> columns) {
        if (cells.size() != columns.size()) {
            return null;
        }
        int[] order = new int[cells.size()];
        boolean[] used = new boolean[columns.size()];
        for (int i = 0; i < cells.size(); i++) {
            order[i] = -1;
            for (int j = 0; j < columns.size(); j++) {
                if (!used[j] && cells.get(i).strip().equalsIgnoreCase(columns.get(j).name())) {
                    order[i] = j;
                    used[j] = true;
                    break;
                }
            }
            if (order[i] < 0) {
                return null;
            }
        }
        return order;
    }

    private static String header(List<Column> columns) {
        StringBuilder b = new StringBuilder();
        for (Column c : columns) {
            b.append(b.length() == 0 ? "" : ",").append(c.name());
        }
        return b.toString();
    }

    /** Splits one CSV line; double quotes may enclose a cell holding commas. */
    static List<String> splitCsv(String line) {
        List<String> cells = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char ch = line.charAt(i);
            if (ch == '"') {
                if (quoted && i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    cur.append('"');
                    i++;
                } else {
                    quoted = !quoted;
                }
            } else if (ch == ',' && !quoted) {
                cells.add(cur.toString());
                cur.setLength(0);
            } else {
                cur.append(ch);
            }
        }
        cells.add(cur.toString());
        return cells;
    }
}
