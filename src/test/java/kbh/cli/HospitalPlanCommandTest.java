package kbh.cli;

import kbh.util.KbhHome;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** {@code kbh plan hospital} (its own JVM: one Policy-Base per process). */
class HospitalPlanCommandTest {
    @Test
    void hospitalPlanAsJson() {
        Path requests = KbhHome.get().resolve("src/main/prolog/cases/hospital_requests.P");
        CliRunner r = CliRunner.run("plan", "hospital", "--requests", requests.toString(), "--json");
        assertEquals(0, r.code(), r.err());
        assertEquals("{\"valid\":true,\"requests\":[3,2,1],\"locations\":[102,111,101,109,109,110]}\n", r.out());
    }

    @Test
    void thesisWordingListsTheScheduleInOrder() {
        Path requests = KbhHome.get().resolve("src/main/prolog/cases/hospital_requests.P");
        CliRunner r = CliRunner.run("plan", "hospital", "--requests", requests.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("Schedule # 1: request 3 (guidePatient by d01 for p03): move from < doctorsRoom > to < vipCabin >"), r.out());
        assertTrue(r.out().contains("Locations: [102,111,101,109,109,110]"), r.out());
    }
}
