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

/** A knowledge-base administrator's own policy folder changes the plan without recompiling. Runs in its own JVM: one Policy-Base per process. */
class CustomPolicyBaseTest {
    private static DeliveryObject obj(long id, String rcvr, boolean confid, boolean urgent) {
        return new DeliveryObject(id, "Mail", rcvr, confid, urgent);
    }

    @Test
    void anotherPolicyDirectoryGivesOtherBehaviourWithoutRecompiling(@TempDir Path dir) throws IOException {
        Path kb = PolicyBaseCopy.of("office", dir);
        Path senior = kb.resolve("senior.P");
        // The administrator's own policy: among equal ranks the newest employee first.
        String text = Files.readString(senior);
        String changed = text.replace("EmpStartDate1 < EmpStartDate2, SrSId = SId1", "EmpStartDate1 > EmpStartDate2, SrSId = SId1")
                .replace("EmpStartDate1 > EmpStartDate2, SrSId=SId2", "EmpStartDate1 < EmpStartDate2, SrSId=SId2")
                .replace("EmpStartDate1 > EmpStartDate2, SrSId = SId2", "EmpStartDate1 < EmpStartDate2, SrSId = SId2");
        assertFalse(text.equals(changed), "the test must change senior.P");
        Files.writeString(senior, changed);
        OfficePlanner custom = new OfficePlanner(new KBPlanner(kb, KBPlanner.DEFAULT_TIME_LIMIT));
        custom.setObjects(DeliveryObject.read(KbhHome.get().resolve("src/main/prolog/cases/office_case2.P")));
        assertEquals(List.of("ali", "kim", "lee", "smith", "park"), custom.plan().persons());
    }
}
