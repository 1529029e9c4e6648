package kbh.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import kbh.planner.SettingFolder;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.setting.PolicySetting;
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
 * @param supervisor a supervisor, not yet activated (a fleet's: its first robot's)
 * @param fleet the fleet, on a world of several robots where one was asked for; else null
 */
record RobotSetup(WorldModel world, String kind, KBPlanner kb, PolicySetting setting,
        ExecutiveSupervisor supervisor, FleetParts fleet) {

    /** A fleet on one floor: its robots, the planner lane they share, the fleet's own timeline. */
    record FleetParts(kbh.fleet.Fleet fleet, kbh.supervisor.PlannerLane lane, Timeline timeline) {
    }

    /** A person's mistake in the options, said in one line. */
    static final class BadOption extends RuntimeException {
        BadOption(String message) {
            super(message);
        }
    }

    /**
     * @param world a bundled setting's name (hospital, office, ...: its world) or a world file
     * @param kind a bundled setting's name, for a world file; or null to find the setting whose world it is
     * @param speed simulated seconds per real second, checked
     * @throws BadOption naming what is wrong
     */
    static RobotSetup build(String world, String kind, KbOptions kbOptions, double speed) {
        return build(world, kind, kbOptions, speed, kb -> { }, null, false, null);
    }

    /**
     * The Policy-Base folder of a robot: --kb; else the bundled setting --kind names; else the bundled setting
     * --world names; else the bundled setting whose world is the --world file.
     */
    private static SettingFolder folder(String world, String kind, KbOptions kbOptions) {
        List<String> names = SettingFolder.bundledNames();
        if (kbOptions.kb != null) {
            return SettingFolder.read(kbOptions.kb);
        }
        if (kind != null) {
            SettingFolder f = SettingFolder.bundled(kind);
            if (f == null) {
                throw new BadOption("unknown --kind '" + kbh.util.Printable.inLine(kind) + "': say one of "
                        + String.join(", ", names) + " (a folder of src/main/prolog/ with a kbh_setting.P)");
            }
            return f;
        }
        if (world == null) {
            return SettingFolder.bundled(SettingFolder.DEFAULT);
        }
        if (names.contains(world.toLowerCase(Locale.ROOT))) {
            return SettingFolder.bundled(world);
        }
        String fileName = Path.of(world).getFileName() == null ? world : Path.of(world).getFileName().toString();
        for (String n : names) {
            SettingFolder f = SettingFolder.bundled(n);
            if (fileName.equals(f.world())) {
                return f;
            }
        }
        throw new BadOption("which setting is " + world + " for? say --kind SETTING (" + String.join(", ", names)
                + ") or --kb DIR");
    }

    /** @return the world the folder's kbh_setting.P names */
    private static Path worldOf(SettingFolder folder) {
        if (folder.world() == null) {
            throw new BadOption("the Policy-Base " + folder.dir() + " names no world (it has no " + SettingFolder.FILE
                    + "): say --world SETTING or --world FILE");
        }
        return folder.worldFile();
    }

    /**
     * @param beforeSetting what is done with the loaded Policy-Base before the setting reads it (a server
     *     puts its stored facts in place)
     * @param memory the Memory Manager (the caller closes it), or null for an empty one of the supervisor's own
     * @param fleet whether a world of several robots runs them all as a fleet (the console's); else the first
     *     alone, and a warning says so
     * @param only the robot of the world to run alone, by name, or null
     */
    static RobotSetup build(String world, String kind, KbOptions kbOptions, double speed,
            java.util.function.Consumer<KBPlanner> beforeSetting, kbh.memory.MemoryManager memory, boolean fleet,
            String only) {
        if (!(speed > 0) || Double.isInfinite(speed)) { // NaN and infinity too
            throw new BadOption("--speed must be more than 0 (1 is real time, 10 is ten times faster)");
        }
        boolean named = world != null && SettingFolder.bundledNames().contains(world.toLowerCase(Locale.ROOT));
        if (world != null && !named && !Files.isRegularFile(Path.of(world))) {
            throw new BadOption("no world file " + world + " (say --world SETTING, one of "
                    + String.join(", ", SettingFolder.bundledNames()) + ", or --world FILE)");
        }
        SettingFolder folder = folder(world, kind, kbOptions);
        Path file = world == null ? worldOf(folder) : named ? SettingFolder.bundled(world).worldFile() : Path.of(world);
        if (!Files.isRegularFile(file)) {
            throw new BadOption("no world file " + file + " (say --world SETTING, one of "
                    + String.join(", ", SettingFolder.bundledNames()) + ", or --world FILE)");
        }
        WorldModel loaded = WorldModel.load(file);
        WorldModel model = loaded;
        if (only != null) {
            model = loaded.asSeenBy(loaded.robots().stream().filter(r -> r.name().equals(only)).findFirst()
                    .orElseThrow(() -> new BadOption(file.getFileName() + " has no robot '" + kbh.util.Printable
                            .inLine(only) + "'; its robots are " + String.join(", ", loaded.robots().stream()
                                    .map(r -> r.name()).toList()))));
        }
        if (fleet && model.robots().size() > 1) {
            KBPlanner kb = kbOptions.load(folder.dir());
            beforeSetting.accept(kb);
            return fleet(model, kb, speed, memory == null ? kbh.memory.MemoryManager.empty() : memory);
        }
        if (model.robots().size() > 1) {
            // What is printed is what is done: the other robots are not on this floor at all.
            org.slf4j.LoggerFactory.getLogger(RobotSetup.class).warn("{} holds {} robots ({}); this command drives"
                    + " {} alone, the others are left out (a fleet runs in kbh scenario, kbh console and kbh"
                    + " serve)", file.getFileName(), model.robots().size(),
                    String.join(", ", model.robots().stream().map(r -> r.name()).toList()),
                    model.robots().get(0).name());
        }
        KBPlanner kb = kbOptions.load(folder.dir());
        beforeSetting.accept(kb);
        Controller controller = new Controller(new SimWorld(model));
        controller.setRealTimeFactor(speed);
        // One setting class over the folder's setting contract: its name is the folder's, never Java's.
        PolicySetting setting = new PolicySetting(kb, model);
        String scenario = setting.name();
        if (memory == null) {
            return new RobotSetup(model, scenario, kb, setting, new ExecutiveSupervisor(setting, controller,
                    new Timeline()), null);
        }
        memory.teach(new kbh.planner.MemoryFacts(kb));
        return new RobotSetup(model, scenario, kb, setting, new ExecutiveSupervisor(setting, controller,
                new Timeline(), memory), null);
    }

    /**
     * Every robot of the world on one floor, each with its own setting (the world as it sees it: it returns to its
     * own start), Controller and supervisor, on one planner lane, under the Policy-Base's fleet policy.
     */
    private static RobotSetup fleet(WorldModel model, KBPlanner kb, double speed, kbh.memory.MemoryManager memory) {
        kbh.planner.FleetPolicy policy;
        try {
            policy = new kbh.planner.FleetPolicy(kb);
        } catch (kbh.planner.PolicyException e) {
            throw new BadOption(model.source().getFileName() + " holds " + model.robots().size() + " robots, and "
                    + e.getMessage());
        }
        memory.teach(new kbh.planner.MemoryFacts(kb));
        kbh.supervisor.PlannerLane lane = new kbh.supervisor.PlannerLane();
        List<kbh.fleet.Fleet.Member> members = new java.util.ArrayList<>();
        PolicySetting firstSetting = null;
        for (SimWorld sim : kbh.sim.SimFloor.fleet(model)) {
            PolicySetting setting = new PolicySetting(kb, model.asSeenBy(sim.start()));
            firstSetting = firstSetting == null ? setting : firstSetting;
            Controller controller = new Controller(sim);
            controller.setRealTimeFactor(speed);
            members.add(new kbh.fleet.Fleet.Member(sim.start().name(), new ExecutiveSupervisor(setting, controller,
                    new Timeline(), memory, lane), sim));
        }
        Timeline line = new Timeline();
        kbh.fleet.Fleet f = new kbh.fleet.Fleet(members, lane, policy, new kbh.fleet.PolicyAssigner(policy), line);
        return new RobotSetup(model, firstSetting.name(), kb, firstSetting, members.get(0).supervisor(),
                new FleetParts(f, lane, line));
    }
}
