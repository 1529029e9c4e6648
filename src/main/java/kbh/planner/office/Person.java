package kbh.planner.office;

import java.nio.file.Path;
import java.util.List;
import kbh.planner.FactsTable;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Type;

/**
 * A member of the office staff: the static EDB fact
 * {@code person(StaffId, Name, Designation, EmploymentStart, Room, Attendance)}.
 */
public record Person(String id, String name, String designation, long employmentStart, long room, String attendance) {
    /** The columns of person/6, as in a CSV file's header. */
    public static final List<Column> COLUMNS = List.of(new Column("id", Type.ATOM), new Column("name", Type.ATOM),
            new Column("designation", Type.ATOM), new Column("start_date", Type.NATURAL), new Column("room", Type.NATURAL),
            new Column("attendance", Type.ATOM));

    /** @return true when the attendance column says the person is in */
    public boolean present() {
        return attendance.equalsIgnoreCase("present");
    }


    /** @return the persons of a facts or CSV file */
    public static List<Person> read(Path file) {
        return FactsTable.requireUniqueKey(FactsTable.read(file, "person", COLUMNS), 0, "staff id").stream()
                .map(r -> new Person(r.text(0), r.text(1), r.text(2), r.number(3), r.number(4), r.text(5)))
                .toList();
    }

}
