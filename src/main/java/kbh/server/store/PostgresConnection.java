package kbh.server.store;

import java.net.ConnectException;
import java.net.NoRouteToHostException;
import java.net.SocketTimeoutException;
import java.net.UnknownHostException;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.SQLException;
import org.postgresql.util.PSQLException;

/**
 * Connections to a PostgreSQL store, and what its failures mean in words: the driver's exceptions name Java classes
 * and protocol states, so an operator is told instead which server could not be reached and why, and a client only
 * that the database failed.
 */
final class PostgresConnection {
    private PostgresConnection() {
    }

    /**
     * @return a new connection, committing each statement
     * @throws StoreException naming HOST:PORT, the database and the user, and why it cannot be used
     */
    static Connection open(PostgresUrl url) {
        try {
            return connect(url);
        } catch (SQLException e) {
            throw new StoreException("cannot use the PostgreSQL store " + url + ": " + whyNot(url, e),
                    "the server's database cannot be reached");
        }
    }

    /** @return a new connection, committing each statement */
    static Connection connect(PostgresUrl url) throws SQLException {
        return DriverManager.getConnection(url.jdbc(), url.credentials());
    }

    /** Why a connection was refused, for the operator: the server at HOST:PORT, the database or the user. */
    static String whyNot(PostgresUrl url, SQLException e) {
        String state = String.valueOf(e.getSQLState());
        String at = "the server at " + url.hostPort();
        return switch (state) {
            case "28P01" -> at + " refused the password of the user " + url.user();
            case "28000" -> at + " does not let the user " + url.user() + " in from here (its pg_hba.conf)";
            case "3D000" -> at + " has no database " + url.database() + " (make it: createdb -O " + url.user() + " "
                    + url.database() + ")";
            case "53300" -> at + " has no connection left (max_connections)";
            case "57P03" -> at + " is starting up or shutting down";
            case "08004" -> at + " asks for a password and the URL gives none";
            case "08P01" -> at + " answered, but not as a PostgreSQL server does (is that its port?)";
            default -> state.startsWith("08") || state.equals("null") ? unreachable(at, e) : at + " refused: "
                    + serverWords(e);
        };
    }

    private static String unreachable(String at, SQLException e) {
        Throwable cause = e.getCause();
        if (cause instanceof ConnectException) {
            return at + " refused the connection (is PostgreSQL running there, listening on that port?)";
        }
        if (cause instanceof UnknownHostException) {
            return "no host of that name is known";
        }
        if (cause instanceof SocketTimeoutException) {
            return at + " did not answer within " + PostgresUrl.CONNECT_SECONDS + " s";
        }
        if (cause instanceof NoRouteToHostException) {
            return "there is no route to " + at;
        }
        return at + " cannot be reached (the network failed: SQLSTATE " + e.getSQLState() + ")";
    }

    /** PostgreSQL's own sentence when the server sent one; else the error's code (the driver's words are Java's). */
    private static String serverWords(SQLException e) {
        if (e instanceof PSQLException p && p.getServerErrorMessage() != null
                && p.getServerErrorMessage().getMessage() != null) {
            return p.getServerErrorMessage().getMessage();
        }
        return "SQLSTATE " + e.getSQLState();
    }

    /** @return true when the failure lost the connection, so that the next call opens another */
    static boolean lost(SQLException e) {
        String s = String.valueOf(e.getSQLState());
        return s.startsWith("08") || s.equals("57P01") || s.equals("57P02") || s.equals("57P03");
    }

    /** Why a read or write failed, in the words a client and the health check are given. */
    static String why(SQLException e) {
        String s = String.valueOf(e.getSQLState());
        if (lost(e)) {
            return "the database server cannot be reached";
        }
        return switch (s) {
            case "53100" -> "the database server's disk is full";
            case "25006" -> "the database is read-only";
            case "40001", "40P01" -> "another process changed the same rows at the same time";
            case "42501" -> "the database's user may not change it";
            default -> s.startsWith("53") ? "the database server is out of resources"
                    : "the database reported an error";
        };
    }
}
