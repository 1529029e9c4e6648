package kbh.supervisor;

import java.util.concurrent.CompletableFuture;

/** The Executive Supervisor's emergency brake, as the HRI Panel sees it (both scenarios). */
public interface EmergencyBrake {
    /** Halts the robot at once; completes true when the supervisor moved to BRAKED. */
    CompletableFuture<Boolean> brake(String reason);

    /** Lets it go on; completes true when the supervisor moved back to IN_SERVICE. */
    CompletableFuture<Boolean> release(String reason);
}
