package kbh.supervisor;

import kbh.controller.Controller;
import kbh.controller.Leg;
import kbh.controller.NavResult;
import kbh.world.Place;

/** One leg to a place, ticked: the Controller's leg, one physics step a tick, holding the drive base. */
final class DriveCommand extends DriveBaseCommand {
    private final Place place;
    private Leg leg;
    private NavResult result;
    private String stoppedBy;

    /** @param name what drives, said to people ("change location to Female Ward") */
    DriveCommand(Controller controller, String name, Place place) {
        super(controller, name);
        this.place = place;
    }

    @Override
    public void initialize() {
        leg = controller.leg(place);
        result = leg.begin();
    }

    @Override
    public Tick execute() {
        if (result == null) {
            result = leg.tick();
        }
        if (result != null) {
            return Tick.DONE;
        }
        leg.step();
        return Tick.STEPPED;
    }

    @Override
    public void end(boolean interrupted, String by) {
        stoppedBy = interrupted ? by : null;
    }

    /** @return how the leg ended */
    NavResult result() {
        return result;
    }

    /** @return who stopped the leg before it ended, or null */
    String stoppedBy() {
        return stoppedBy;
    }
}
