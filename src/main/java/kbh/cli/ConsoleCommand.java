package kbh.cli;

import java.io.InputStream;
import java.io.PrintStream;
import java.net.URI;
import java.net.URISyntaxException;
import java.util.List;
import java.util.concurrent.Callable;
import kbh.hri.Console;
import kbh.hri.ConsoleIo;
import kbh.hri.PlainConsoleIo;
import kbh.hri.RemoteConsole;
import kbh.hri.SupervisorConsole;
import kbh.hri.remote.RemoteException;
import kbh.hri.remote.RobotClient;
import kbh.hri.TerminalConsoleIo;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code kbh console}: the text-mode HRI Panel and Executive Supervisor front-end, the robot running while you type. */
@Command(name = "console", mixinStandardHelpOptions = true,
        description = {"Talk to the robot: log in, request services, schedule, start, stop, ask why.",
            "On a terminal: line editing, history, tab completion; from a pipe: one command a line."})
public final class ConsoleCommand implements Callable<Integer> {
    @Mixin
    RobotOptions robotOptions;
    @Mixin
    MemoryOptions memoryOptions;

    @Option(names = "--connect", paramLabel = "URL",
            description = "Be an HRI panel of a kbh serve at URL (e.g. http://127.0.0.1:8080) instead of running a robot.")
    String connect;

    @Option(names = "--plain", description = "Read plain lines even on a terminal (no editing or status line).")
    boolean plain;

    private final InputStream in;
    private final PrintStream out;

    /** Reads the keyboard and writes the screen. */
    public ConsoleCommand() {
        this(System.in, System.out);
    }

    /** Reads commands from in and writes to out, line by line (for scripts and tests). */
    public ConsoleCommand(InputStream in, PrintStream out) {
        this.in = in;
        this.out = out;
    }

    @Override
    public Integer call() {
        if (connect != null) {
            return remote();
        }
        try (kbh.memory.MemoryManager memory = memoryOptions.open()) {
            RobotSetup robot;
            try {
                robot = robotOptions.buildRobotOrFleet(memory);
            } catch (RobotSetup.BadOption e) {
                out.println("kbh: " + kbh.util.Printable.of(e.getMessage()));
                return ExceptionExitCodes.INSTANCE.getExitCode(e);
            }
            try (ConsoleIo io = openIo()) {
                // One console for every setting: its request form is the setting contract's form/1.
                if (robot.fleet() != null) {
                    RobotSetup.FleetParts f = robot.fleet();
                    new kbh.hri.FleetConsole(io, f.fleet(), f.lane(), f.timeline()).run();
                } else {
                    new SupervisorConsole(io, robot.supervisor()).run();
                }
            }
            return ExitCodes.OK;
        }
    }

    private int remote() {
        URI base;
        try {
            base = new URI(connect);
        } catch (URISyntaxException e) {
            base = null;
        }
        if (base == null || !List.of("http", "https").contains(String.valueOf(base.getScheme())) || base.getHost() == null) {
            out.println("kbh: --connect needs the server's address, e.g. --connect http://127.0.0.1:8080, not '" + connect
                    + "'");
            return ExitCodes.BAD_INPUT;
        }
        RobotClient client = new RobotClient(base);
        try {
            client.get("/api/health");
        } catch (RemoteException e) {
            out.println("kbh: " + kbh.util.Printable.of(e.getMessage()));
            return ExceptionExitCodes.INSTANCE.getExitCode(e);
        }
        try (ConsoleIo io = openIo()) {
            new RemoteConsole(io, client).run();
        }
        return ExitCodes.OK;
    }

    private ConsoleIo openIo() {
        // JLine only when both ends are a real terminal; a pipe or a test gets plain lines.
        if (!plain && in == System.in && out == System.out && System.console() != null) {
            TerminalConsoleIo t = TerminalConsoleIo.open();
            if (t != null) {
                return t;
            }
        }
        return new PlainConsoleIo(in, out);
    }

    /** For trying the console without {@code kbh}: {@code java -cp target/kbh.jar kbh.cli.ConsoleCommand}. */
    public static void main(String[] args) {
        System.exit(new CommandLine(new ConsoleCommand()).execute(args));
    }
}
