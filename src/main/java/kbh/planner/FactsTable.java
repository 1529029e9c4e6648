package kbh.planner;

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
        return name.endsWith(".csv") ? CsvFacts.read(file, columns) : readFacts(file, functor, columns);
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

    /** @return the cell as the column's type: a Long for numbers and flags, the stripped text for atoms */
    static Object convert(String raw, boolean isInteger, Column c, String where) {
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

    /** @return the column names, comma-separated */
    static String header(List<Column> columns) {
        StringBuilder b = new StringBuilder();
        for (Column c : columns) {
            b.append(b.length() == 0 ? "" : ",").append(c.name());
        }
        return b.toString();
    }
}
