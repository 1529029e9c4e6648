package kbh.planner.hospital;

import java.nio.file.Path;
import java.util.List;
import kbh.planner.FactsTable;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Type;

/**
 * A user's request for a hospital service: the dynamic EDB fact
 * {@code service_request(Id, Service, RequestedBy, RequestedFor, From, To)} of section 5.3.2.
 */
public record ServiceRequest(long id, String service, String requestedBy, String requestedFor, String from,
        String to) {
    /** The columns of service_request/6, as in a CSV file's header. */
    public static final List<Column> COLUMNS = List.of(new Column("id", Type.NATURAL), new Column("service", Type.ATOM),
            new Column("requested_by", Type.ATOM), new Column("requested_for", Type.ATOM),
            new Column("from", Type.ATOM), new Column("to", Type.ATOM));


    /** @return the requests of a facts or CSV file */
    public static List<ServiceRequest> read(Path file) {
        return FactsTable.requireUniqueKey(FactsTable.read(file, "service_request", COLUMNS), 0, "request id").stream()
                .map(r -> new ServiceRequest(r.number(0), r.text(1), r.text(2), r.text(3), r.text(4), r.text(5)))
                .toList();
    }
}
