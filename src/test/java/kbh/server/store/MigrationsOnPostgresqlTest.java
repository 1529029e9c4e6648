package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.sql.Connection;
import java.sql.ResultSet;
import java.sql.Statement;
import java.util.HashMap;
import java.util.Map;
import kbh.memory.Migrations;
import org.junit.jupiter.api.AutoClose;
import org.junit.jupiter.api.Test;

/** The same migration files make the schema on PostgreSQL, with its own types where SQLite's words mean more. */
class MigrationsOnPostgresqlTest {
    @AutoClose
    private static final PostgresCluster pg = new PostgresCluster(); // one cluster a class; a database a test

    @Test
    void theMigrationsMakeEveryTableWith64BitIdsAndMilliseconds() throws Exception {
        String url = pg.newDatabase();
        String db = url.substring(url.lastIndexOf('/') + 1);
        Migrations.migrate(pg.jdbcUrl(db), PostgresCluster.ROLE, pg.password(), Migrations.Dialect.POSTGRESQL);
        Migrations.migrate(pg.jdbcUrl(db), PostgresCluster.ROLE, pg.password(), Migrations.Dialect.POSTGRESQL);
        Map<String, String> types = new HashMap<>();
        try (Connection c = pg.connect(db); Statement s = c.createStatement();
                ResultSet rs = s.executeQuery("SELECT table_name || '.' || column_name, data_type || ' '"
                        + " || is_identity FROM information_schema.columns WHERE table_schema = 'public'")) {
            while (rs.next()) {
                types.put(rs.getString(1), rs.getString(2));
            }
        }
        assertEquals("bigint NO", types.get("users.locked_until"), "epoch milliseconds outgrow 32 bits");
        assertEquals("bigint YES", types.get("request_states.seq"));
        assertEquals("bigint YES", types.get("experiences.id"));
        assertEquals("bigint NO", types.get("events.sim_ms"));
        assertEquals("double precision NO", types.get("experience_legs.driven_m"));
        assertEquals("integer NO", types.get("facts.position"), "V2 is the same text on both");
        assertEquals("text NO", types.get("requests.service"));
        assertEquals("text NO", types.get("requests.robot"), "V6");
        assertEquals("timestamp with time zone NO", types.get("requests.lease_until"), "V7");
        try (Connection c = pg.connect(db); Statement s = c.createStatement();
                ResultSet rs = s.executeQuery("SELECT COUNT(*), SUM(CASE WHEN success THEN 1 ELSE 0 END)"
                        + " FROM flyway_schema_history WHERE version IS NOT NULL")) {
            rs.next();
            assertEquals(rs.getInt(1), rs.getInt(2), "every migration succeeded");
            assertEquals(10, rs.getInt(1), "V1..V10, applied once though migrated twice");
        }
    }
}
