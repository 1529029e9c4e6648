package kbh.setting;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.TreeSet;
import kbh.planner.KBPlanner;
import kbh.planner.SettingContract;
import kbh.planner.SettingContract.Plan;
import kbh.planner.SettingContract.Req;
import kbh.planner.hospital.HospitalPlanner;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/**
 * The care home's plan kept as requests come and go gives plan/3's answer while residents go out and come back
 * (issue 28): its order puts a resident who is out last, so each absence is a change of knowledge after which the
 * entries are asked again. A Policy-Base folder with no Java: the key is its sorted_service_request.P's.
 */
class KeptPlanCareHomeTest {
    @Test
    void arrivalsAndAbsencesArePlannedAsPlan3Plans() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("carehome"), KBPlanner.DEFAULT_TIME_LIMIT);
        SettingContract contract = new SettingContract(kb);
        HospitalPlanner attendance = new HospitalPlanner(kb);
        String[] places = {"kitchen", "nursesStation", "room1", "room2", "room3", "room4", "lounge", "diningRoom",
            "room5", "room6", "garden"};
        String[] staff = {"n01", "c01", "c02"};
        String[] residents = {"r01", "r02", "r03", "r04", "r05", "r06"};
        String[] services = {"deliverMeal", "deliverMedicine", "escortResident", "deliverObject"};
        Random r = new Random(17);
        KeptPlan kept = new KeptPlan(contract, kb::knowledgeVersion);
        List<Req> outstanding = new ArrayList<>();
        TreeSet<String> out = new TreeSet<>();
        int compared = 0;
        for (long id = 1; id <= 150; id++) {
            String from = places[r.nextInt(places.length)];
            String to = places[r.nextInt(places.length)];
            Req q = new Req(id, services[r.nextInt(services.length)], staff[r.nextInt(staff.length)],
                    residents[r.nextInt(residents.length)], from, to, null);
            if (from.equals(to) || contract.intake(q, outstanding).refusal() != null) {
                continue;
            }
            outstanding.add(q);
            if (r.nextInt(10) == 0) {
                String who = residents[r.nextInt(residents.length)];
                if (!out.remove(who)) {
                    out.add(who);
                }
                attendance.setAbsent(out);
                kb.knowledgeChanged();
            }
            Plan expected = contract.plan(outstanding, Map.of());
            Plan actual = kept.plan(outstanding, Map.of());
            assertEquals(expected.order(), actual.order(), "request " + id + ", out: " + out);
            assertEquals(expected.summary(), actual.summary());
            compared++;
        }
        assertTrue(compared > 50 && outstanding.size() > KeptPlan.ALWAYS_COMPARED, compared + " plans compared");
        assertNull(kept.givenUp());
    }
}
