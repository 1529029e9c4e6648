package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** The Executive Supervisor's states of Fig. 5.3.3-3: legal transitions work, illegal ones are refused. */
class StateMachineTest {
    @Test
    void braking_resuming_and_shutting_down_through_braked() {
        StateMachine m = new StateMachine();
        assertEquals(SupervisorState.IDLE, m.state());
        m.activate();
        assertEquals(SupervisorState.IN_SERVICE, m.state());
        m.brake();
        assertEquals(SupervisorState.BRAKED, m.state());
        m.resume();
        assertEquals(SupervisorState.IN_SERVICE, m.state());
        m.shutdown();
        assertEquals(SupervisorState.IDLE, m.state());
    }

    @Test
    void illegalTransitionsAreRefused() {
        StateMachine m = new StateMachine();
        assertThrows(IllegalStateException.class, m::brake);
        assertThrows(IllegalStateException.class, m::resume);
        assertThrows(IllegalStateException.class, m::shutdown);
        m.activate();
        assertThrows(IllegalStateException.class, m::activate);
        assertThrows(IllegalStateException.class, m::resume);
        assertEquals(SupervisorState.IN_SERVICE, m.state());
    }
}
