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

/** A policy that runs past the time limit gets a clear error and the last good plan stays. Runs in its own JVM: one Policy-Base per process. */
class PlannerTimeLimitTest {
    private static DeliveryObject obj(long id, String rcvr, boolean confid, boolean urgent) {
        return new DeliveryObject(id, "Mail", rcvr, confid, urgent);
    }

    @Test
    void aPolicyThatRunsTooLongIsStoppedAndTheLastGoodPlanStays(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("office", dir);
        OfficePlanner slow = new OfficePlanner(new KBPlanner(kb, Duration.ofMillis(300)));
        slow.setObjects(List.of(obj(1, "ali", false, true)));
        DeliveryPlan good = slow.plan();
        assertTrue(good.valid());
        // An administrator's extra rank rule that loops for ever once two Directors must be compared.
        Path senior = kb.resolve("senior.P");
        Files.writeString(senior, Files.readString(senior)
                + "\nrank(SId, 7) :- person(SId,_,'Director',_,_,_), repeat, fail.\n");
        OfficePlanner looping = new OfficePlanner(new KBPlanner(kb, Duration.ofMillis(300)));
        looping.setPersons(List.of(new Person("ali", "A. Ali", "Director", 200404, 8406, "Present"),
                new Person("kim", "B. Kim", "Director", 200407, 8408, "Present")));
        looping.setObjects(List.of(obj(1, "ali", false, true)));
        DeliveryPlan first = looping.plan();
        assertTrue(first.valid(), "one urgent receiver needs no seniority comparison");
        looping.setObjects(List.of(obj(1, "ali", false, true), obj(2, "kim", false, true)));
        PlannerTimeoutException e = assertThrows(PlannerTimeoutException.class, looping::plan);
        assertTrue(e.getMessage().contains("300 ms"), e.getMessage());
        // Named as kbh check names a loop: the rule, its file and the line of its clause.
        assertTrue(e.getMessage().contains("the rule that keeps running is rank/2 (" + senior + ":"), e.getMessage());
        assertSame(first, looping.lastGoodPlan());
    }
}
