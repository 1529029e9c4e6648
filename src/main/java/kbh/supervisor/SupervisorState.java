package kbh.supervisor;

/** The working states of the Executive Supervisor (thesis Fig. 5.3.3-3). */
public enum SupervisorState {
    /** Off: no thread serves, the robot does not move. */
    IDLE,
    /** The four threads run; services are planned and executed. */
    IN_SERVICE,
    /** The robot is halted by the emergency brake, an exception or a shut-down in progress. */
    BRAKED
}
