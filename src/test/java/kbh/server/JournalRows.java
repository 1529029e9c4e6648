package kbh.server;

import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.util.ArrayList;
import java.util.List;

/** Reads a data folder's journal as the tests check it: straight from its SQLite file, as an operator would. */
final class JournalRows {
    private JournalRows() {
    }

    /** @return the first column of each row the query gives, as text */
    static List<String> column(Path data, String sql) throws Exception {
        List<String> out = new ArrayList<>();
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"));
                ResultSet rs = c.createStatement().executeQuery(sql)) {
            while (rs.next()) {
                out.add(rs.getString(1));
            }
        }
        return out;
    }
}
