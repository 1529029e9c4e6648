package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import kbh.util.KbhHome;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A policy folder with a syntax error fails at start-up, naming file and line. Runs in its own JVM: one Policy-Base per process. */
class BrokenPolicyBaseTest {
    private static DeliveryObject obj(long id, String rcvr, boolean confid, boolean urgent) {
        return new DeliveryObject(id, "Mail", rcvr, confid, urgent);
    }

    @Test
    void brokenPolicyFileFailsAtStartWithFileAndLine(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("office", dir);
        Path senior = kb.resolve("senior.P");
        Files.writeString(senior, Files.readString(senior) + "\nrank(SId, 9) :- person(SId,_,_,_,_,_)), oops.\n");
        PolicyLoadException e = assertThrows(PolicyLoadException.class,
                () -> new KBPlanner(kb, KBPlanner.DEFAULT_TIME_LIMIT));
        assertTrue(e.getMessage().contains("senior.P:"), e.getMessage());
    }
}
