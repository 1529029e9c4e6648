package kbh.server.store;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.UserPrincipal;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.UUID;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

/**
 * A real PostgreSQL server for one test class: Debian's own binaries, a cluster made in a temporary folder by
 * {@code initdb} as the {@code postgres} user (PostgreSQL refuses to run as root), listening on a free loopback
 * port with its socket in that folder, so that it meets no other cluster on the machine. It holds a login role
 * {@value #ROLE} with a password and no superuser right, as a deployed server would; {@link #newDatabase()} gives
 * each test a database of its own. Closing stops the cluster at once and deletes the folder.
 *
 * <p>There is no stand-in: without root or without the binaries it fails, in one sentence, saying what to do,
 * so that a machine that cannot run these tests says so instead of passing them by skipping.
 */
public final class PostgresCluster implements AutoCloseable {
    /** The role the tests connect as: the owner of the databases, not a superuser. */
    public static final String ROLE = "kbh";
    private static final Path DEBIAN = Path.of("/usr/lib/postgresql");

    private final Path folder;
    private final Path bin;
    private final Path data;
    private final int port;
    private final String superPassword = UUID.randomUUID().toString();
    private final String password = UUID.randomUUID().toString();
    /** Stops the server and deletes the folder of a cluster nobody closed, when the test JVM ends. */
    private final Thread stopAtExit = new Thread(this::close, "postgres-cluster-stop");
    private int databases;

    /** Makes and starts the cluster, with the role {@value #ROLE} and its database {@code kbh}. */
    public PostgresCluster() {
        bin = binaries();
        try {
            folder = Files.createTempDirectory("kbh-pg");
            data = folder.resolve("data");
            Path pw = folder.resolve("pw");
            Files.writeString(pw, superPassword + "\n");
            giveToPostgres(folder);
            run(List.of(bin.resolve("initdb").toString(), "-D", data.toString(), "-U", "postgres", "--pwfile=" + pw,
                    "--auth-local=peer", "--auth-host=scram-sha-256", "-E", "UTF8", "--locale=C.UTF-8"));
            Files.delete(pw);
            port = start();
            Runtime.getRuntime().addShutdownHook(stopAtExit); // a test JVM that dies leaves no server behind
            try (Connection c = DriverManager.getConnection(jdbcUrl("postgres"), "postgres", superPassword);
                    Statement s = c.createStatement()) {
                s.execute("CREATE ROLE " + ROLE + " LOGIN PASSWORD '" + password + "'");
                s.execute("CREATE DATABASE kbh OWNER " + ROLE);
            }
        } catch (IOException | SQLException e) {
            close();
            throw new IllegalStateException("could not start a PostgreSQL cluster for the tests: " + e.getMessage(), e);
        }
    }

    /** The newest {@code /usr/lib/postgresql/<version>/bin} that has both initdb and pg_ctl, after checking root. */
    private static Path binaries() {
        if (!"root".equals(System.getProperty("user.name"))) {
            throw new IllegalStateException("the PostgreSQL tests start their own cluster as the postgres user through"
                    + " runuser, which needs root: run them as root (./kbh test)");
        }
        try (Stream<Path> versions = Files.isDirectory(DEBIAN) ? Files.list(DEBIAN) : Stream.empty()) {
            return versions.map(v -> v.resolve("bin"))
                    .filter(b -> Files.isExecutable(b.resolve("initdb")) && Files.isExecutable(b.resolve("pg_ctl")))
                    .max(Comparator.comparingInt(PostgresCluster::major))
                    .orElseThrow(() -> new IllegalStateException("the PostgreSQL tests need Debian's PostgreSQL"
                            + " server (no initdb and pg_ctl under " + DEBIAN + "/<version>/bin): install it with"
                            + " apt-get install postgresql, or run ./kbh test, which installs it"));
        } catch (IOException e) {
            throw new IllegalStateException("cannot read " + DEBIAN + ": " + e.getMessage(), e);
        }
    }

    private static int major(Path bin) {
        try {
            return Integer.parseInt(bin.getParent().getFileName().toString());
        } catch (NumberFormatException e) {
            return -1; // an odd folder name loses to every numbered version
        }
    }

    private static void giveToPostgres(Path folder) throws IOException {
        UserPrincipal postgres;
        try {
            postgres = folder.getFileSystem().getUserPrincipalLookupService().lookupPrincipalByName("postgres");
        } catch (java.nio.file.attribute.UserPrincipalNotFoundException e) {
            throw new IOException("this machine has no user postgres to run initdb as; Debian's postgresql makes"
                    + " it (apt-get install postgresql)");
        }
        Files.setOwner(folder, postgres);
        Files.setOwner(folder.resolve("pw"), postgres);
    }

    /**
     * Starts the server on a free port. A port found free may be taken before the server binds it, so a refused
     * start is tried again on another port a few times.
     */
    private int start() throws IOException {
        IOException last = null;
        for (int attempt = 0; attempt < 3; attempt++) {
            int p = freePort();
            try {
                run(List.of(bin.resolve("pg_ctl").toString(), "-D", data.toString(), "-l",
                        folder.resolve("server.log").toString(), "-w", "-t", "60", "-o",
                        "-c listen_addresses=127.0.0.1 -p " + p + " -k " + folder
                                // a test database need not survive a power cut: spare the shared disk the syncs
                                + " -c fsync=off -c synchronous_commit=off -c full_page_writes=off", "start"));
                return p;
            } catch (IOException e) {
                last = e;
            }
        }
        throw last;
    }

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    /** Runs a PostgreSQL program as the postgres user; a failure carries the end of what it printed. */
    private void run(List<String> command) throws IOException {
        List<String> asPostgres = new ArrayList<>(List.of("runuser", "-u", "postgres", "--"));
        asPostgres.addAll(command);
        Path out = Files.createTempFile("kbh-pg-run", ".txt");
        try {
            Process p = new ProcessBuilder(asPostgres).directory(folder.toFile()).redirectErrorStream(true)
                    .redirectOutput(out.toFile()).start();
            if (!p.waitFor(120, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException(command.get(0) + " did not finish within 120 s");
            }
            if (p.exitValue() != 0) {
                throw new IOException(Path.of(command.get(0)).getFileName() + " exited " + p.exitValue() + ": "
                        + tail(out) + tail(folder.resolve("server.log")));
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while " + command.get(0) + " ran");
        } finally {
            Files.deleteIfExists(out);
        }
    }

    private static String tail(Path f) throws IOException {
        if (!Files.exists(f)) {
            return "";
        }
        String s = Files.readString(f, StandardCharsets.UTF_8).strip();
        return s.length() > 1500 ? "..." + s.substring(s.length() - 1500) : s;
    }

    /** @return the temporary folder that holds the cluster, its log and its socket */
    public Path folder() {
        return folder;
    }

    /** @return the port the server listens on, on 127.0.0.1 */
    public int port() {
        return port;
    }

    /** @return the password of {@value #ROLE} */
    public String password() {
        return password;
    }

    /** @return the JDBC URL of a database of the cluster, without credentials */
    public String jdbcUrl(String database) {
        return "jdbc:postgresql://127.0.0.1:" + port + "/" + database;
    }

    /** @return the URL a person gives {@code kbh serve --store}: {@code postgresql://kbh:PW@127.0.0.1:PORT/DB} */
    public String url(String database) {
        return "postgresql://" + ROLE + ":" + password + "@127.0.0.1:" + port + "/" + database;
    }

    /** @return the URL of a new, empty database owned by {@value #ROLE}, so that each test starts from nothing */
    public synchronized String newDatabase() {
        String name = "kbh_" + (++databases);
        try (Connection c = DriverManager.getConnection(jdbcUrl("postgres"), "postgres", superPassword);
                Statement s = c.createStatement()) {
            s.execute("CREATE DATABASE " + name + " OWNER " + ROLE); // the role itself may not make databases
        } catch (SQLException e) {
            throw new IllegalStateException("could not make the database " + name + ": " + e.getMessage(), e);
        }
        return url(name);
    }

    /** @return a new connection as {@value #ROLE} to a database of the cluster */
    public Connection connect(String database) throws SQLException {
        return DriverManager.getConnection(jdbcUrl(database), ROLE, password);
    }

    /** Restarts the server, as an operator's restart would: every open connection is cut. */
    public void restart() {
        try {
            run(List.of(bin.resolve("pg_ctl").toString(), "-D", data.toString(), "-m", "fast", "-w", "-t", "60",
                    "restart")); // with the options it was started with (postmaster.opts)
        } catch (IOException e) {
            throw new IllegalStateException("could not restart the tests' PostgreSQL: " + e.getMessage(), e);
        }
    }

    private void stop() {
        if (data != null && Files.exists(data.resolve("postmaster.pid"))) {
            try {
                run(List.of(bin.resolve("pg_ctl").toString(), "-D", data.toString(), "-m", "immediate", "-w", "stop"));
            } catch (IOException e) {
                // the folder is deleted below; a server left running dies with the machine's next boot
            }
        }
    }

    @Override
    public void close() {
        stop();
        try {
            Runtime.getRuntime().removeShutdownHook(stopAtExit);
        } catch (IllegalStateException | IllegalArgumentException e) {
            // the JVM is already shutting down, or the hook was never added: stop() ran either way
        }
        if (folder != null) {
            delete(folder);
        }
    }

    /**
     * Deletes the folder. The server's last processes may still be removing their files just after pg_ctl
     * returns, and a walk that meets a file gone fails: a few tries, a moment apart.
     */
    private static void delete(Path folder) {
        for (int attempt = 0; attempt < 20 && Files.exists(folder); attempt++) {
            try (Stream<Path> all = Files.walk(folder)) {
                all.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            } catch (IOException | java.io.UncheckedIOException e) {
                // tried again below
            }
            if (Files.exists(folder)) {
                try {
                    Thread.sleep(100);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return; // a temporary folder left behind is the OS's to clean
                }
            }
        }
    }
}
