package kbh.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import kbh.world.Place;
import kbh.world.WorldModel;
import kbh.world.WorldRenderer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code kbh world}: look at a world file (the thesis's Stage environment) without running a scenario. */
@Command(name = "world", mixinStandardHelpOptions = true,
        description = "Inspect a world file.",
        subcommands = {WorldCommand.Render.class, WorldCommand.Places.class})
public final class WorldCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        spec.commandLine().usage(spec.commandLine().getErr());
        return ExitCodes.BAD_INPUT;
    }

    /** {@code kbh world render FILE -o out.png}. */
    @Command(name = "render", mixinStandardHelpOptions = true,
            description = "Draw walls, places, people's routes and the robot start to a PNG.")
    static final class Render implements Callable<Integer> {
        @Spec
        CommandSpec spec;

        @Parameters(index = "0", paramLabel = "FILE", description = "world file")
        Path file;

        @Option(names = {"-o", "--output"}, paramLabel = "PNG", required = true, description = "output image")
        Path output;

        @Option(names = "--scale", paramLabel = "PX", defaultValue = "25", description = "pixels per metre (default: ${DEFAULT-VALUE})")
        double scale;

        /** The most pixels per metre: a wall then is a few pixels of a 1 cm grid. */
        static final double MAX_SCALE = 400;
        /** The largest image drawn, in pixels: about 400 MB of memory as ARGB. */
        static final long MAX_PIXELS = 100_000_000L;

        @Override
        public Integer call() {
            PrintWriter err = spec.commandLine().getErr();
            if (!(scale >= 1 && scale <= MAX_SCALE)) { // NaN too
                err.println("kbh: --scale must be from 1 to " + (int) MAX_SCALE + " pixels per metre, not " + scale);
                return ExitCodes.BAD_INPUT;
            }
            Optional<WorldModel> world = WorldArgs.load(file, err);
            if (world.isEmpty()) {
                return ExitCodes.BAD_INPUT;
            }
            double[] b = world.get().bounds();
            double pixels = (b[2] - b[0] + 2) * scale * ((b[3] - b[1] + 2) * scale);
            if (pixels > MAX_PIXELS) {
                err.println(String.format(java.util.Locale.ROOT, "kbh: the image would have %.0f million pixels at"
                        + " --scale %s; at most %d million: give a smaller --scale", pixels / 1e6, scale,
                        MAX_PIXELS / 1_000_000));
                return ExitCodes.BAD_INPUT;
            }
            try {
                new WorldRenderer(world.get(), scale).write(output);
            } catch (IOException e) {
                err.println("kbh: cannot write " + output + ": " + kbh.util.TextFiles.why(e));
                return ExitCodes.BAD_INPUT; // a path the user gave that cannot be written
            }
            spec.commandLine().getOut().println("wrote " + output);
            return ExitCodes.OK;
        }
    }

    /** {@code kbh world places FILE}. */
    @Command(name = "places", mixinStandardHelpOptions = true, description = "List the named places of a world.")
    static final class Places implements Callable<Integer> {
        @Spec
        CommandSpec spec;

        @Parameters(index = "0", paramLabel = "FILE", description = "world file")
        Path file;

        @Override
        public Integer call() {
            Optional<WorldModel> world = WorldArgs.load(file, spec.commandLine().getErr());
            if (world.isEmpty()) {
                return ExitCodes.BAD_INPUT;
            }
            PrintWriter out = spec.commandLine().getOut();
            out.printf(Locale.ROOT, "%-22s %6s  %-22s %8s %8s%n", "name", "id", "label", "x", "y");
            for (Place p : world.get().places()) {
                out.printf(Locale.ROOT, "%-22s %6s  %-22s %8.2f %8.2f%n", p.name(), p.id() >= 0 ? p.id() : "-",
                        p.label(), p.x(), p.y());
            }
            return ExitCodes.OK;
        }
    }
}
