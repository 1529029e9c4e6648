package kbh.supervisor;

import java.util.function.BooleanSupplier;
import kbh.controller.Controller;
import kbh.sim.SimWorld;

/**
 * Standing at a place, ticked: until a condition holds (every hand-over confirmed), for at most some simulated
 * seconds, or until the stand is called off; the world goes on stepping meanwhile.
 */
final class StandCommand extends DriveBaseCommand {
    private final long steps;
    private final BooleanSupplier done;
    private Controller.Pacer pacer;
    private long taken;

    /** @param done asked before each step (the step observers may have made it true) */
    StandCommand(Controller controller, String name, double seconds, BooleanSupplier done) {
        super(controller, name);
        this.steps = Math.round(seconds / SimWorld.DT);
        this.done = done;
    }

    @Override
    public void initialize() {
        pacer = controller.pacer();
    }

    @Override
    public Tick execute() {
        if (taken >= steps || done.getAsBoolean() || !controller.standStep(pacer)) {
            return Tick.DONE;
        }
        taken++;
        return Tick.STEPPED;
    }
}
