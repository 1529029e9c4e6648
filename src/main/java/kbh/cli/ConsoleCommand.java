package kbh.cli;

import kbh.util.KbhHome;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import kbh.controller.Controller;
import kbh.hri.Console;
import kbh.hri.ConsoleIo;
import kbh.hri.HospitalConsole;
import kbh.hri.OfficeConsole;
import kbh.hri.PlainConsoleIo;
import kbh.hri.TerminalConsoleIo;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.office.OfficePlanner;
import kbh.sim.SimWorld;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.setting.hospital.HospitalSetting;
import kbh.setting.office.OfficeSetting;
import kbh.util.Timeline;
import kbh.world.WorldModel;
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
    KbOptions kbOptions;

    @Option(names = "--world", paramLabel = "hospital|office|FILE", defaultValue = "hospital",
            description = "The bundled hospital or office world, or a world file (default: ${DEFAULT-VALUE}).")
    String world;

    @Option(names = "--kind", paramLabel = "hospital|office",
            description = "Which service a world FILE is for (default: office when it has a secretaryDesk place).")
    String kind;

    @Option(names = "--speed", paramLabel = "N", defaultValue = "1",
            description = "Simulated seconds per real second (default: ${DEFAULT-VALUE}, real time).")
    double speed;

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
        if (!(speed > 0) || Double.isInfinite(speed)) { // NaN and infinity too
            out.println("kbh: --speed must be more than 0 (1 is real time, 10 is ten times faster)");
            return ExitCodes.BAD_INPUT;
        }
        Path file = switch (world.toLowerCase(Locale.ROOT)) {
            case "hospital", "office" -> KbhHome.worlds().resolve(world.toLowerCase(Locale.ROOT) + ".world");
            default -> Path.of(world);
        };
        if (!Files.isRegularFile(file)) {
            out.println("kbh: no world file " + file + " (say --world hospital, --world office or --world FILE)");
            return ExitCodes.BAD_INPUT;
        }
        WorldModel model = WorldModel.load(file);
        String scenario = kind != null ? kind.toLowerCase(Locale.ROOT)
                : model.findPlace("secretaryDesk").isPresent() ? "office" : "hospital";
        if (!List.of("hospital", "office").contains(scenario)) {
            out.println("kbh: unknown --kind '" + kind + "': say hospital or office");
            return ExitCodes.BAD_INPUT;
        }
        KBPlanner kb = kbOptions.load(scenario);
        Controller controller = new Controller(new SimWorld(model));
        controller.setRealTimeFactor(speed);
        Timeline timeline = new Timeline();
        try (ConsoleIo io = openIo()) {
            Console console;
            if (scenario.equals("office")) {
                OfficeSetting office = new OfficeSetting(new OfficePlanner(kb), model);
                console = new OfficeConsole(io, new ExecutiveSupervisor(office, controller, timeline), office);
            } else {
                HospitalSetting hospital = new HospitalSetting(new HospitalPlanner(kb), model);
                console = new HospitalConsole(io, new ExecutiveSupervisor(hospital, controller, timeline), hospital,
                        model);
            }
            console.run();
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
