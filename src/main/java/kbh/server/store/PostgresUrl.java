package kbh.server.store;

import java.net.URI;
import java.net.URISyntaxException;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.util.Properties;

/**
 * Where a PostgreSQL store is: {@code postgresql://USER:PASSWORD@HOST:PORT/DATABASE} as libpq and most tools write
 * it, or the same after {@code jdbc:}. The password never appears in what is shown ({@link #toString()}): the URL
 * is printed in errors and logs.
 *
 * @param query what followed {@code ?}, handed to the driver as it is (for instance {@code sslmode=require}), or ""
 */
public record PostgresUrl(String host, int port, String database, String user, String password, String query) {
    /** The port PostgreSQL listens on when the URL names none. */
    public static final int DEFAULT_PORT = 5432;
    /** How long to wait for the server before saying it cannot be reached: long enough for a busy server. */
    static final int CONNECT_SECONDS = 5;

    /** @return true when the text is meant as a PostgreSQL URL (the caller then parses it) */
    public static boolean isOne(String url) {
        return url.startsWith("postgresql://") || url.startsWith("jdbc:postgresql://")
                || url.startsWith("postgres://");
    }

    /**
     * @throws StoreException saying what a store URL looks like, when the text is not one (the password masked)
     */
    public static PostgresUrl parse(String url) {
        String plain = url.startsWith("jdbc:") ? url.substring("jdbc:".length()) : url;
        URI u;
        try {
            u = new URI(plain);
        } catch (URISyntaxException e) {
            throw malformed(url, "it is no URL (" + e.getReason() + ")");
        }
        if (!"postgresql".equals(u.getScheme()) && !"postgres".equals(u.getScheme())) {
            throw malformed(url, "it does not begin with postgresql://");
        }
        if (u.getHost() == null) {
            throw malformed(url, "it names no host");
        }
        String db = u.getRawPath() == null ? "" : decode(u.getRawPath().replaceFirst("^/", ""));
        if (db.isEmpty() || db.contains("/")) {
            throw malformed(url, "it names no database after the host (…@HOST:PORT/DATABASE)");
        }
        String info = u.getRawUserInfo();
        if (info == null || info.isEmpty()) {
            throw malformed(url, "it names no user (postgresql://USER:PASSWORD@…)");
        }
        int colon = info.indexOf(':');
        String user = decode(colon < 0 ? info : info.substring(0, colon));
        String password = colon < 0 ? null : decode(info.substring(colon + 1));
        return new PostgresUrl(u.getHost(), u.getPort() < 0 ? DEFAULT_PORT : u.getPort(), db, user, password,
                u.getRawQuery() == null ? "" : u.getRawQuery());
    }

    private static String decode(String s) {
        return URLDecoder.decode(s.replace("+", "%2B"), StandardCharsets.UTF_8); // a '+' in a password stays one
    }

    private static StoreException malformed(String url, String why) {
        return new StoreException("the store " + masked(url) + " is not a PostgreSQL URL: " + why + "; write it as"
                + " postgresql://USER:PASSWORD@HOST:PORT/DATABASE");
    }

    /** @return the text with whatever stands between {@code ://USER:} and {@code @} hidden */
    static String masked(String url) {
        return url.replaceFirst("(://[^:/@]*:)[^@]*@", "$1***@");
    }

    /** @return the driver's URL: host, port, database and the query, with a connect timeout unless one is given */
    public String jdbc() {
        String q = query.contains("connectTimeout=") ? query
                : (query.isEmpty() ? "" : query + "&") + "connectTimeout=" + CONNECT_SECONDS;
        return "jdbc:postgresql://" + hostPort() + "/" + database + "?" + q;
    }

    /** @return the user and password for the driver */
    Properties credentials() {
        Properties p = new Properties();
        p.setProperty("user", user);
        if (password != null) {
            p.setProperty("password", password);
        }
        return p;
    }

    /** @return HOST:PORT, with brackets round an IPv6 address */
    public String hostPort() {
        return (host.contains(":") && !host.startsWith("[") ? "[" + host + "]" : host) + ":" + port;
    }

    /** @return the URL without its password, as errors and logs show it */
    @Override
    public String toString() {
        return "postgresql://" + user + "@" + hostPort() + "/" + database;
    }
}
