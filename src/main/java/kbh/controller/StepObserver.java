package kbh.controller;

import kbh.sim.SimWorld;

/**
 * Called on the stepping (robot controller) thread after every physics step, so the Executive
 * Supervisor can inject scripted requests at exact simulated times and check the brake.
 */
@FunctionalInterface
public interface StepObserver {
    void afterStep(SimWorld sim);
}
