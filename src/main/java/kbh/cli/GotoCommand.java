package kbh.cli;

import kbh.util.KbhHome;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import kbh.controller.Controller;
import kbh.controller.NavOutcome;
import kbh.controller.NavResult;
import kbh.sim.RobotState;
import kbh.sim.SimWorld;
import kbh.world.Point2;
import kbh.world.WorldModel;
import kbh.world.WorldRenderer;
import kbh.util.Angles;
import kbh.util.JsonOutput;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code kbh goto}: one navigation leg of the Controller in a world, reported like the thesis's Stage runs. */
@Command(name = "goto", mixinStandardHelpOptions = true,
        description = "Drive the simulated robot from one place to another and report how it went.")
public final class GotoCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--world", paramLabel = "FILE", description = "world file (default: worlds/hospital.world)")
    Path world;

    @Option(names = "--from", paramLabel = "P", description = "start: place name, id, label or x,y metres (default: the world's robot start)")
    String from;

    @Option(names = "--to", paramLabel = "Q", required = true, description = "goal: place name, id, label or x,y metres")
    String to;

    @Option(names = "--json", description = "print the result as JSON")
    boolean json;

    @Option(names = "--png", paramLabel = "FILE", description = "draw the world and the driven trajectory to this PNG")
    Path png;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Path file = world != null ? world : KbhHome.worlds().resolve("hospital.world");
        Optional<WorldModel> loaded = WorldArgs.load(file, err);
        if (loaded.isEmpty()) {
            return ExitCodes.BAD_INPUT;
        }
        WorldModel model = loaded.get();
        String fromName = model.robot().name() + " start";
        if (from != null) {
            Optional<WorldArgs.Target> start = WorldArgs.resolve(model, from);
            if (start.isEmpty()) {
                err.println(WorldArgs.unknownPlace(model, from));
                return ExitCodes.BAD_INPUT;
            }
            fromName = start.get().name();
            double yaw = start.get().place() != null ? start.get().place().yaw() : model.robot().yaw();
            model = model.withRobotStart(start.get().x(), start.get().y(), yaw);
        }
        Optional<WorldArgs.Target> goal = WorldArgs.resolve(model, to);
        if (goal.isEmpty()) {
            err.println(WorldArgs.unknownPlace(model, to));
            return ExitCodes.BAD_INPUT;
        }
        Controller controller = new Controller(new SimWorld(model));
        NavResult r = controller.goTo(goal.get().x(), goal.get().y(), goal.get().name());
        if (json) {
            out.println(JsonOutput.line(GotoJson.of(fromName, goal.get().name(), r, controller.sim())));
        } else {
            print(out, fromName, goal.get().name(), r, controller.sim());
        }
        if (png != null) {
            try {
                RobotState f = r.finalPose();
                new WorldRenderer(model).withTrajectory(r.trajectory())
                        .withMarker(new Point2(f.x(), f.y()), r.outcome().name()).write(png);
            } catch (IOException e) {
                err.println("kbh: cannot write " + png + ": " + kbh.util.TextFiles.why(e));
                return ExitCodes.BAD_INPUT; // a path the user gave that cannot be written
            }
        }
        return r.outcome() == NavOutcome.ARRIVED ? ExitCodes.OK : ExitCodes.REJECTED;
    }

    /** @return simulated seconds as hh:mm:ss.s, the thesis's Table 5.3.4-1 clock */
    public static String clock(double seconds) {
        long tenths = Math.round(seconds * 10);
        long h = tenths / 36000;
        long m = tenths / 600 % 60;
        long s = tenths / 10 % 60;
        return String.format(Locale.ROOT, "%02d:%02d:%02d.%d", h, m, s, tenths % 10);
    }

    private static void print(PrintWriter out, String from, String to, NavResult r, SimWorld sim) {
        RobotState f = r.finalPose();
        out.printf(Locale.ROOT, "outcome:          %s%n", r.outcome());
        out.printf(Locale.ROOT, "from -> to:       %s -> %s%n", from, to);
        out.printf(Locale.ROOT, "simulated time:   %s (%.2f s)%n", clock(r.duration()), r.duration());
        out.printf(Locale.ROOT, "path length:      %.2f m%n", r.pathLength());
        out.printf(Locale.ROOT, "closest approach: %s (wall %s, person %s)%n", metres(r.closestApproach()),
                metres(sim.closestWall()), metres(sim.closestPerson()));
        out.printf(Locale.ROOT, "final pose:       x=%.3f y=%.3f yaw=%.1f deg (%.3f m from the goal)%n",
                f.x(), f.y(), Angles.degrees(f.yaw()), r.localizationError());
        out.printf(Locale.ROOT, "reason:           %s%n", r.reason());
    }

    private static String metres(double d) {
        return Double.isInfinite(d) ? "none seen" : String.format(Locale.ROOT, "%.2f m", d);
    }
}
