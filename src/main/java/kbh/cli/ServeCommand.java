package kbh.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.ArrayList;
import java.util.List;
import kbh.planner.AccessPolicy;
import kbh.planner.StoredFacts;
import kbh.server.FactsAdmin;
import kbh.server.KbhServer;
import kbh.server.RobotControlUnit;
import kbh.server.UserAdmin;
import kbh.server.auth.Accounts;
import kbh.server.auth.Secrets;
import kbh.server.store.FolderLock;
import kbh.server.store.Store;
import kbh.server.store.StoreException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code kbh serve}: the robot control system as a server (the thesis's
 * reference deployment, section 4.3): the robot runs continuously and HRI
 * panels reach it over HTTP; every request is journalled in the data folder.
 */
@Command(name = "serve", mixinStandardHelpOptions = true,
        description = {"Run the robot continuously and serve the HRI panels' HTTP API (docs/openapi.yaml).",
            "Requests, their states, events and the audit log are kept in the data folder (SQLite)."})
public final class ServeCommand implements Callable<Integer> {
    @Mixin
    RobotOptions robotOptions;

    @Option(names = "--data", paramLabel = "DIR", defaultValue = "kbh-data",
            description = "The data folder: users, requests, events, audit (default: ${DEFAULT-VALUE}).")
    Path data;

    @Option(names = "--store", paramLabel = "postgresql://USER:PASSWORD@HOST:PORT/DB",
            description = {"A PostgreSQL database that the robots of a fleet share, one kbh serve --robot NAME each"
                    + " (instead of --data): the journal, accounts, facts and memory are the database's, and each"
                    + " robot claims the requests it serves with a lease, which returns them to the others if the"
                    + " process dies (docs/postgresql.md)."})
    String storeUrl;

    @Option(names = "--port", paramLabel = "N", defaultValue = "8080",
            description = "TCP port; 0 picks a free one (default: ${DEFAULT-VALUE}).")
    int port;

    @Option(names = "--bind", paramLabel = "ADDRESS", defaultValue = "127.0.0.1",
            description = "Address to listen on (default: ${DEFAULT-VALUE}, this machine only).")
    String bind;

    @Option(names = "--allow-host", paramLabel = "NAME",
            description = {"A DNS name of this machine that clients may use (repeat for more). IP addresses and"
                    + " localhost always work; other names are refused, so that no web page can reach the robot"
                    + " by renaming its own address (DNS rebinding)."})
    List<String> allowHosts = new ArrayList<>();

    @Option(names = "--session-minutes", paramLabel = "N", defaultValue = "480",
            description = "How long a log-in lasts, in minutes (default: ${DEFAULT-VALUE}, a shift).")
    long sessionMinutes;

    private final PrintStream out;
    private final CountDownLatch stopped = new CountDownLatch(1);
    private final CountDownLatch closed = new CountDownLatch(1);
    private volatile KbhServer running;

    public ServeCommand() {
        this(System.out);
    }

    /** Writes its messages to out (for tests, which run it in-process and call {@link #stop()}). */
    public ServeCommand(PrintStream out) {
        this.out = out;
    }

    /** @return the endpoints of the running server ("GET /api/plan", ...), none before it listens */
    public java.util.List<String> routes() {
        KbhServer s = running;
        return s == null ? java.util.List.of() : s.routes();
    }

    /** Stops a running server as SIGTERM does. */
    public void stop() {
        stopped.countDown();
    }

    @Option(names = "--facts", paramLabel = "keep|replace|merge", defaultValue = "merge",
            converter = FactsChoice.class,
            description = "On a data folder that holds facts already (users, persons, rooms): keep the stored ones,"
                    + " replace them with the Policy-Base folder's, or merge (the stored ones, and each of the"
                    + " folder's whose id the store lacks: nothing is lost; default: ${DEFAULT-VALUE}).")
    FactsAdmin.AtStart factsAtStart;

    /** keep, replace or merge, in any case; anything else is named with the three words. */
    static final class FactsChoice implements picocli.CommandLine.ITypeConverter<FactsAdmin.AtStart> {
        @Override
        public FactsAdmin.AtStart convert(String value) {
            for (FactsAdmin.AtStart a : FactsAdmin.AtStart.values()) {
                if (a.name().equalsIgnoreCase(value)) {
                    return a;
                }
            }
            throw new picocli.CommandLine.TypeConversionException("'" + kbh.util.Printable.inLine(value)
                    + "' is none of keep, replace, merge");
        }
    }

    @Option(names = "--retention-days", paramLabel = "DAYS", defaultValue = "" + kbh.memory.MemoryManager.DEFAULT_RETENTION_DAYS,
            description = "Erase remembered experiences older than this on start (default: ${DEFAULT-VALUE}).")
    int retentionDays;

    @Override
    public Integer call() {
        if (port < 0 || port > 65535) {
            return bad("--port must be from 0 to 65535, not " + port);
        }
        if (sessionMinutes < 1 || sessionMinutes > 7 * 24 * 60) {
            return bad("--session-minutes must be from 1 to 10080 (a week), not " + sessionMinutes);
        }
        if (retentionDays < 1) {
            return bad("--retention-days must be at least 1, not " + retentionDays);
        }
        try {
            if (storeUrl != null) {
                return onSharedStore();
            }
            try (FolderLock lock = FolderLock.take(data); Store store = Store.open(data);
                    kbh.server.store.DatabaseLease lease = kbh.server.store.DatabaseLease.claim(store, lock);
                    kbh.memory.MemoryManager memory = kbh.memory.MemoryManager.open(store.file(), retentionDays,
                            java.time.LocalDate::now)) {
                // The Long-Term Memory is the data folder's own database: the same file, its own connection.
                return serve(store, memory, null, "data folder " + data.toAbsolutePath().normalize());
            }
        } catch (RobotSetup.BadOption | StoreException | kbh.memory.MemoryException e) {
            out.println("kbh: " + kbh.util.Printable.of(e.getMessage()));
            return ExceptionExitCodes.INSTANCE.getExitCode(e);
        } finally {
            closed.countDown();
        }
    }

    /**
     * One robot of a fleet on a PostgreSQL database that its robot processes share: the journal, the accounts, the
     * facts and the memory are the database's; requests go into its pool, and this robot claims what it serves.
     */
    private int onSharedStore() {
        if (robotOptions.robot == null) {
            return bad("--store serves one robot per process: say which with --robot NAME (a robot of the world;"
                    + " each of the others in a kbh serve of its own on the same --store)");
        }
        kbh.server.store.PostgresUrl pg = kbh.server.store.PostgresUrl.parse(storeUrl);
        try (Store store = Store.open(storeUrl); kbh.memory.MemoryManager memory = kbh.memory.MemoryManager.open(
                kbh.memory.LongTermMemory.onPostgresql(pg.jdbc(), pg.user(), pg.password(), pg.toString()),
                retentionDays, java.time.LocalDate::now)) {
            return serve(store, memory, new kbh.server.store.RequestPool(store), "store " + store.where());
        }
    }

    private int serve(Store store, kbh.memory.MemoryManager memory, kbh.server.store.RequestPool pool, String where) {
        {
            List<String> factsSaid = new ArrayList<>();
            FactsAdmin[] facts = new FactsAdmin[1];
            RobotSetup robot = robotOptions.buildRobotOrFleet(kb -> {
                facts[0] = new FactsAdmin(new StoredFacts(kb), store);
                factsSaid.addAll(facts[0].applyAtStart(factsAtStart));
            }, memory);
            String held = store.setting("setting");
            if (held != null && !held.equals(robot.kind())) {
                return bad("the " + where + " holds the " + held + "'s requests; serve the " + held
                        + " world from it, or give " + (pool == null ? "--data another folder" : "--store another"
                                + " database"));
            }
            store.putSetting("setting", robot.kind());
            AccessPolicy access = new AccessPolicy(robot.kb());
            // kbh users add asks this list, which the server keeps as the facts change: whom the policy knows.
            Runnable knownUsers = () -> store.putSetting(Store.KNOWN_USERS, String.join(",", access.users()));
            knownUsers.run();
            facts[0].afterChange(knownUsers);
            int run = store.startRun(robot.kind(), robot.world().source().toString());
            Accounts accounts = new Accounts(store, access::role, Duration.ofMinutes(sessionMinutes),
                    Clock.systemUTC());
            RobotSetup.FleetParts f = robot.fleet();
            try (RobotControlUnit unit = pool != null ? new RobotControlUnit(robot.supervisor(), robot.world(), access,
                    store, accounts, run, pool, fleetPolicy(robot)) : f == null ? new RobotControlUnit(robot.supervisor(), robot.world(),
                    access, store, accounts, run) : new RobotControlUnit(f.fleet(), f.lane(), f.timeline(),
                    robot.world(), access, store, accounts, run)) {
                unit.start();
                try (KbhServer server = listen(unit, store, facts[0])) {
                    running = server;
                    firstManager(store); // only once it listens: a secret printed for a server that never ran is noise
                    factsSaid.forEach(line -> out.println("kbh serve: " + line));
                    out.println("kbh serve: the " + robot.kind() + (pool != null ? " robot " + robotOptions.robot
                            + " of a fleet" : f == null ? " robot" : " fleet of "
                            + f.fleet().robots().size() + " robots (" + String.join(", ", f.fleet().robots().stream()
                                    .map(kbh.fleet.Fleet.Member::name).toList()) + ")") + " at http://" + bind + ":"
                            + server.port()
                            + "/ (" + where + ", start " + run + "); Ctrl-C stops it");
                    out.println("listening on port " + server.port());
                    out.flush();
                    Runtime.getRuntime().addShutdownHook(new Thread(this::stopAndWait, "kbh-serve-stop"));
                    return waitForEnd(unit);
                }
            }
        }
    }

    /** @return the Policy-Base's fleet policy, which robots on a shared database decide by */
    private static kbh.planner.FleetPolicy fleetPolicy(RobotSetup robot) {
        try {
            return new kbh.planner.FleetPolicy(robot.kb());
        } catch (kbh.planner.PolicyException e) {
            throw new RobotSetup.BadOption("a robot of a fleet on a shared --store needs its fleet policy, and "
                    + e.getMessage());
        }
    }

    /** SIGINT or SIGTERM: the main thread closes the server, the robot and the journal; the JVM waits for it. */
    private void stopAndWait() {
        stopped.countDown();
        try {
            closed.await(10, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private KbhServer listen(RobotControlUnit unit, Store store, FactsAdmin facts) {
        try {
            return new KbhServer(unit, new UserAdmin(unit, store), facts).allowHosts(allowHosts).start(bind, port);
        } catch (RuntimeException e) {
            String why = rootMessage(e);
            throw new RobotSetup.BadOption("cannot listen on " + bind + ":" + port + " (" + why + "); "
                    + (String.valueOf(why).contains("in use") ? "is another server on that port? give --port N, or"
                            + " --port 0 for a free one" : "--bind takes an address of this machine, e.g. 127.0.0.1"));
        }
    }

    /** Runs until SIGINT/SIGTERM, or until the robot's controller thread ends, which ends the server with why. */
    private int waitForEnd(RobotControlUnit unit) {
        try {
            while (!stopped.await(200, TimeUnit.MILLISECONDS)) {
                if (!unit.robotControllerRunning()) {
                    out.println("kbh serve: the robot controller thread" + (unit.isFleet() ? "s of every robot"
                            : "") + " stopped; the server stops too (the journal keeps every outstanding request for"
                            + " the next start)");
                    return ExitCodes.REJECTED;
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        out.println("kbh serve: stopping; outstanding requests stay in the journal for the next start");
        return ExitCodes.OK;
    }

    /** On an empty data folder, makes the manager account and shows its secret this once. */
    private void firstManager(Store store) {
        if (!store.users().isEmpty()) {
            return;
        }
        String secret = Secrets.generate();
        if (!store.addUser("manager", Secrets.hash(secret))) {
            return; // another robot's process on the same database made it first, and showed its secret
        }
        store.audit(null, "add user", "allowed", null, "manager, at the first start");
        out.println("kbh serve: made the account 'manager' with the one-time secret " + secret);
        out.println("  It is shown only now. Log in with it, then set your own: kbh users passwd manager --data "
                + data + " (or PUT /api/users/manager/secret); add the staff with kbh users add ID.");
    }

    private int bad(String message) {
        out.println("kbh: " + message);
        return ExitCodes.BAD_INPUT;
    }

    private static String rootMessage(Throwable e) {
        while (e.getCause() != null) {
            e = e.getCause();
        }
        return e.getMessage();
    }
}
