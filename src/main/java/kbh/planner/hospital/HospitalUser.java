package kbh.planner.hospital;

import java.nio.file.Path;
import java.util.List;
import kbh.planner.FactsTable;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Type;

/** A user of the hospital robot: the static EDB fact {@code user(Id, Name, Category, Designation, Office)}. */
public record HospitalUser(String id, String name, String category, String designation, String office) {
    /** The columns of user/5, as in a CSV file's header. */
    public static final List<Column> COLUMNS = List.of(new Column("id", Type.ATOM), new Column("name", Type.ATOM),
            new Column("category", Type.ATOM), new Column("designation", Type.ATOM), new Column("office", Type.ATOM));

    /** @return the users of a facts or CSV file */
    public static List<HospitalUser> read(Path file) {
        return FactsTable.requireUniqueKey(FactsTable.read(file, "user", COLUMNS), 0, "user id").stream()
                .map(r -> new HospitalUser(r.text(0), r.text(1), r.text(2), r.text(3), r.text(4))).toList();
    }
}
