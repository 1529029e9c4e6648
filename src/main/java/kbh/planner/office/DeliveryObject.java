package kbh.planner.office;

import java.util.List;
import kbh.planner.FactsTable;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Type;

/**
 * One object of a delivery request: the dynamic EDB fact
 * {@code object(Id, Category, Receiver, IsConfidential, IsUrgent)} of section 5.2.2.
 */
public record DeliveryObject(long id, String category, String receiver, boolean confidential, boolean urgent) {
    /** The columns of object/5, as in a CSV file's header. */
    public static final List<Column> COLUMNS = List.of(new Column("id", Type.NATURAL), new Column("category", Type.ATOM),
            new Column("receiver", Type.ATOM), new Column("confidential", Type.FLAG), new Column("urgent", Type.FLAG));


    /** @return the objects of a facts or CSV file */
    public static List<DeliveryObject> read(java.nio.file.Path file) {
        return FactsTable.requireUniqueKey(FactsTable.read(file, "object", COLUMNS), 0, "object id").stream()
                .map(r -> new DeliveryObject(r.number(0), r.text(1), r.text(2), r.number(3) == 1, r.number(4) == 1))
                .toList();
    }
}
