package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;
import java.util.stream.Collectors;
import kbh.planner.HospitalProbe;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;
import kbh.util.KbhHome;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The plain Java floor of the hospital planner benchmark orders the requests exactly as the hospital
 * Policy-Base does, on generated hospitals with many ties; the generator makes what the benchmark claims
 * (every category, users with several requests, valid requests only); a difference is reported, not timed.
 */
class HospitalFloorMatchesPolicyBaseTest {
    private static HospitalPlanner hospital;
    private static HospitalProbe probe;

    @BeforeAll
    static void load() {
        hospital = new HospitalPlanner(new KBPlanner(KbhHome.policyBase("hospital"), Duration.ofSeconds(60)));
        probe = new HospitalProbe(hospital.kb());
    }

    @Test
    void sameOrderAndLocationsAsPolicyBaseOnGeneratedHospitals() {
        for (int n : List.of(1, 2, 5, 10, 37, 100, 250)) {
            for (long seed = 1; seed <= 3; seed++) {
                HospitalKb kb = HospitalKb.generate(n, seed);
                hospital.setUsers(kb.users());
                hospital.setRequests(kb.requests());
                HospitalFloorPlanner floor = new HospitalFloorPlanner(kb);
                String where = n + " requests, seed " + seed;
                assertEquals(0, probe.refusals(), where);
                assertEquals(probe.sortedRequests(), floor.sortedRequests(), where);
                assertEquals(probe.servicePlan(), floor.servicePlan(), where);
                ServicePlan plan = hospital.plan();
                assertTrue(plan.valid(), where + ": " + plan.refused());
                assertEquals(plan.requests(), floor.sortedRequests(), where);
                assertEquals(plan.locations(), floor.servicePlan(), where);
            }
        }
    }

    @Test
    void generatedHospitalsHaveEveryRankAndTies() {
        HospitalKb kb = HospitalKb.generate(100, 54);
        assertEquals(kb, HospitalKb.generate(100, 54));
        assertNotEquals(kb, HospitalKb.generate(100, 55));
        assertEquals(50, kb.users().size());
        Map<String, HospitalUser> byId = kb.users().stream()
                .collect(Collectors.toMap(HospitalUser::id, Function.identity()));
        Map<String, Long> perRequester = kb.requests().stream()
                .collect(Collectors.groupingBy(ServiceRequest::requestedBy, Collectors.counting()));
        Set<Integer> ranks = perRequester.keySet().stream().map(id -> HospitalKb.rank(byId.get(id)))
                .collect(Collectors.toSet());
        assertEquals(Set.of(101, 201, 301, 311, 321), ranks, "every category makes requests");
        assertTrue(perRequester.values().stream().anyMatch(c -> c >= 3), "a user with several requests");
        Map<Integer, Long> requestersPerRank = perRequester.keySet().stream()
                .collect(Collectors.groupingBy(id -> HospitalKb.rank(byId.get(id)), Collectors.counting()));
        assertTrue(requestersPerRank.get(321) >= 10, "many regular patients tie: " + requestersPerRank);
        // even the smallest hospital has all five kinds of user
        assertEquals(Set.of(101, 201, 301, 311, 321), HospitalKb.generate(1, 54).users().stream()
                .map(HospitalKb::rank).collect(Collectors.toSet()));
    }

    @Test
    void aDifferentAnswerIsAnErrorNamingWhere() {
        HospitalPlannerBenchmark.requireSame("x", 3, List.of(1L, 2L, 3L), List.of(1L, 2L, 3L));
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> HospitalPlannerBenchmark.requireSame("sorted_service_request/1", 3, List.of(1L, 2L, 3L),
                        List.of(1L, 3L, 2L)));
        assertEquals("sorted_service_request/1 at 3 requests: the Java floor and the Policy-Base differ at "
                + "position 2 (floor 2, Prolog 3)", e.getMessage());
        assertThrows(IllegalStateException.class,
                () -> HospitalPlannerBenchmark.requireSame("service_plan/1", 1, List.of(101L, 102L), null));
    }

    @Test
    void floorFollowsTheRankNotTheId() {
        // a regular patient asks first, a doctor last: the doctor is served first, ties keep arrival order
        List<HospitalUser> users = List.of(new HospitalUser("p1", "P", "patient", "Regular Patient", "maleWard"),
                new HospitalUser("d1", "D", "doctor", "Medical Officer", "doctorsRoom"),
                new HospitalUser("p2", "Q", "patient", "Regular Patient", "femaleWard"));
        List<ServiceRequest> reqs = List.of(new ServiceRequest(1, "provideInfo", "p1", "p1", "maleWard", "nursesRoom"),
                new ServiceRequest(2, "provideInfo", "p2", "p2", "femaleWard", "vipCabin"),
                new ServiceRequest(3, "guidePatient", "p1", "p1", "maleWard", "drugStore"),
                new ServiceRequest(4, "guidePatient", "d1", "p2", "doctorsRoom", "femaleWard"));
        HospitalFloorPlanner floor = new HospitalFloorPlanner(new HospitalKb(users, reqs));
        assertEquals(List.of(4L, 1L, 2L, 3L), floor.sortedRequests());
        assertEquals(List.of(102L, 109L, 110L, 101L, 109L, 111L, 110L, 104L), floor.servicePlan());
        hospital.setUsers(users);
        hospital.setRequests(reqs);
        assertEquals(floor.sortedRequests(), probe.sortedRequests());
        assertEquals(floor.servicePlan(), probe.servicePlan());
    }
}
