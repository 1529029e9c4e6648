package kbh.supervisor;

import java.util.Set;
import kbh.controller.Controller;
import kbh.service.Command;

/** A command that moves or stands the robot: it holds the drive base while it runs. */
abstract class DriveBaseCommand implements Command {
    protected final Controller controller;
    private final String name;

    /** @param name what the robot does, said to people ("change location to Female Ward") */
    DriveBaseCommand(Controller controller, String name) {
        this.controller = controller;
        this.name = name;
    }

    @Override
    public final String name() {
        return name;
    }

    @Override
    public final Set<Resource> requirements() {
        return Set.of(Resource.DRIVE_BASE);
    }
}
