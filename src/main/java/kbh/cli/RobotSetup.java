package kbh.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.office.OfficePlanner;
import kbh.setting.CatalogueSetting;
import kbh.setting.hospital.HospitalSetting;
import kbh.setting.office.OfficeSetting;
import kbh.sim.SimWorld;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import kbh.world.WorldModel;

/**
 * What the console and the server both build before the robot runs: the
 * world, which setting it is for, the Policy-Base, the setting's plug-in, and
 * an Executive Supervisor on a simulated robot.
 *
 * @param kb the loaded Policy-Base
 * @param setting the setting's plug-in
 * @param supervisor a supervisor, not yet activated
 */
record RobotSetup(WorldModel world, String kind, KBPlanner kb, CatalogueSetting setting,
        ExecutiveSupervisor supervisor) {

    /** A person's mistake in the options, said in one line. */
    static final class BadOption extends RuntimeException {
        BadOption(String message) {
            super(message);
        }
    }

    /**
     * @param world "hospital", "office" or a world file
     * @param kind "hospital", "office", or null to tell by the world (office when it has a secretaryDesk)
     * @param speed simulated seconds per real second, checked
     * @throws BadOption naming what is wrong
     */
    static RobotSetup build(String world, String kind, KbOptions kbOptions, double speed) {
        return build(world, kind, kbOptions, speed, kb -> { }, null);
    }

    /**
     * @param beforeSetting what is done with the loaded Policy-Base before the setting reads it (a server
     *     puts its stored facts in place)
     * @param memory the Memory Manager (the caller closes it), or null for an empty one of the supervisor's own
     */
    static RobotSetup build(String world, String kind, KbOptions kbOptions, double speed,
            java.util.function.Consumer<KBPlanner> beforeSetting, kbh.memory.MemoryManager memory) {
        if (!(speed > 0) || Double.isInfinite(speed)) { // NaN and infinity too
            throw new BadOption("--speed must be more than 0 (1 is real time, 10 is ten times faster)");
        }
        Path file = switch (world.toLowerCase(Locale.ROOT)) {
            case "hospital", "office" -> KbhHome.worlds().resolve(world.toLowerCase(Locale.ROOT) + ".world");
            default -> Path.of(world);
        };
        if (!Files.isRegularFile(file)) {
            throw new BadOption("no world file " + file + " (say --world hospital, --world office or --world FILE)");
        }
        WorldModel model = WorldModel.load(file);
        String scenario = kind != null ? kind.toLowerCase(Locale.ROOT)
                : model.findPlace("secretaryDesk").isPresent() ? "office" : "hospital";
        if (!List.of("hospital", "office").contains(scenario)) {
            throw new BadOption("unknown --kind '" + kind + "': say hospital or office");
        }
        KBPlanner kb = kbOptions.load(scenario);
        beforeSetting.accept(kb);
        Controller controller = new Controller(new SimWorld(model));
        controller.setRealTimeFactor(speed);
        CatalogueSetting setting = scenario.equals("office") ? new OfficeSetting(new OfficePlanner(kb), model)
                : new HospitalSetting(new HospitalPlanner(kb), model);
        if (memory == null) {
            return new RobotSetup(model, scenario, kb, setting, new ExecutiveSupervisor(setting, controller,
                    new Timeline()));
        }
        memory.teach(new kbh.planner.MemoryFacts(kb));
        return new RobotSetup(model, scenario, kb, setting, new ExecutiveSupervisor(setting, controller,
                new Timeline(), memory));
    }
}
