package kbh.cli;

import java.util.function.Consumer;
import kbh.planner.KBPlanner;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** The options of every command that runs a robot (console, serve): which world, which setting, how fast. */
public final class RobotOptions {
    @Mixin
    KbOptions kbOptions;

    @Option(names = "--world", paramLabel = "SETTING|FILE",
            description = "A bundled setting (hospital, office, ...: a folder of src/main/prolog/ with a"
                + " kbh_setting.P), whose world the robot runs in, or a world file (default: the world of --kb's"
                + " or --kind's setting, else hospital).")
    String world;

    @Option(names = "--kind", paramLabel = "SETTING",
            description = "Which bundled setting a world FILE is for (default: the one whose kbh_setting.P names"
                + " that world).")
    String kind;

    @Option(names = "--robot", paramLabel = "NAME",
            description = "On a world of several robots, run this one of them alone (kbh serve --store: one robot"
                + " per process, the robots sharing one database).")
    String robot;

    @Option(names = "--speed", paramLabel = "X", defaultValue = "1",
            description = "Simulated seconds per real second (default: ${DEFAULT-VALUE}, real time).")
    double speed;

    @Option(names = "--handovers", paramLabel = "immediate|confirmed", defaultValue = "immediate",
            description = {"immediate: a hand-over is done on arrival (default); confirmed: the robot waits at each"
                + " hand-over the Policy-Base names until someone confirms it (received ID), as long as the"
                + " Policy-Base says, then applies its failure action."})
    String handOvers;

    /** @throws RobotSetup.BadOption naming what is wrong */
    RobotSetup build(kbh.memory.MemoryManager memory) {
        return build(kb -> { }, memory, false);
    }

    /** @return the robot, or on a world of several robots the fleet of them all */
    RobotSetup buildRobotOrFleet(kbh.memory.MemoryManager memory) {
        return build(kb -> { }, memory, true);
    }

    /**
     * @param beforeSetting what is done with the loaded Policy-Base before the setting reads it
     * @return a lone robot, or on a world of several robots the fleet
     */
    RobotSetup buildRobotOrFleet(Consumer<KBPlanner> beforeSetting, kbh.memory.MemoryManager memory) {
        return build(beforeSetting, memory, true);
    }

    /**
     * @param beforeSetting what is done with the loaded Policy-Base before the setting reads it
     * @param memory the Memory Manager the robot learns from and writes to
     */
    RobotSetup build(Consumer<KBPlanner> beforeSetting, kbh.memory.MemoryManager memory) {
        return build(beforeSetting, memory, false);
    }

    private RobotSetup build(Consumer<KBPlanner> beforeSetting, kbh.memory.MemoryManager memory, boolean fleet) {
        if (!handOvers.equals("immediate") && !handOvers.equals("confirmed")) {
            throw new RobotSetup.BadOption("--handovers must be immediate (done on arrival) or confirmed (the robot"
                    + " waits for received ID), not '" + kbh.util.Printable.inLine(handOvers) + "'");
        }
        RobotSetup setup = RobotSetup.build(world, kind, kbOptions, speed, beforeSetting, memory,
                fleet && robot == null, robot);
        boolean confirmed = handOvers.equals("confirmed");
        if (setup.fleet() == null) {
            setup.supervisor().confirmHandOvers(confirmed);
        } else {
            setup.fleet().fleet().robots().forEach(m -> m.supervisor().confirmHandOvers(confirmed));
        }
        return setup;
    }
}
