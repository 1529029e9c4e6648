package kbh.server.store;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import org.junit.jupiter.api.Test;

/** The tests' own PostgreSQL: a real server, reached by password on loopback, gone with its folder once closed. */
class PostgresClusterTest {
    @Test
    void aClusterServesItsRoleByPasswordAndLeavesNothingBehind() throws Exception {
        Path socketDir;
        int port;
        try (PostgresCluster pg = new PostgresCluster()) {
            port = pg.port();
            String url = pg.newDatabase();
            String db = url.substring(url.lastIndexOf('/') + 1);
            try (Connection c = pg.connect(db); Statement s = c.createStatement();
                    ResultSet rs = s.executeQuery("SELECT current_user, current_database(), version(),"
                            + " (SELECT rolsuper FROM pg_roles WHERE rolname = current_user)")) {
                rs.next();
                assertEquals(PostgresCluster.ROLE, rs.getString(1));
                assertEquals(db, rs.getString(2));
                assertFalse(rs.getBoolean(4), "the tests' role is no superuser, as a deployed one is not");
                System.out.println("PostgreSQL under test: " + rs.getString(3));
            }
            assertThrows(SQLException.class, () -> DriverManager.getConnection(pg.jdbcUrl(db), PostgresCluster.ROLE,
                    "not the password"), "the loopback port asks for the password");
            socketDir = pg.folder();
            assertTrue(Files.exists(socketDir.resolve(".s.PGSQL." + port)), "its socket is in its own folder");
        }
        assertFalse(Files.exists(socketDir), "the folder is deleted");
        assertThrows(java.io.IOException.class, () -> new Socket("127.0.0.1", port).close(), "the server is stopped");
    }
}
