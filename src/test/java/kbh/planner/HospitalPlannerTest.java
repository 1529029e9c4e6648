package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import kbh.util.KbhHome;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The hospital plans of section 5.3.4, before and after the doctor's request, through JPL. */
class HospitalPlannerTest {
    private static final ServiceRequest PATIENT = new ServiceRequest(1, "provideInfo", "p02", "p03", "femaleWard", "maleWard");
    private static final ServiceRequest NURSE = new ServiceRequest(2, "deliverMedicine", "n01", "p02", "nursesRoom", "femaleWard");
    private static final ServiceRequest DOCTOR = new ServiceRequest(3, "guidePatient", "d01", "p03", "doctorsRoom", "vipCabin");

    private HospitalPlanner planner;

    @BeforeEach
    void load() {
        planner = new HospitalPlanner(new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT));
    }

    @Test
    void nurseBeforePatientBeforeTheDoctorArrives() {
        planner.setRequests(List.of(PATIENT, NURSE));
        ServicePlan p = planner.plan();
        assertEquals(List.of(2L, 1L), p.requests());
        assertEquals(List.of(101L, 109L, 109L, 110L), p.locations());
    }

    @Test
    void theDoctorsRequestGoesFirstOnceItArrives() {
        planner.setRequests(List.of(PATIENT, NURSE, DOCTOR));
        ServicePlan p = planner.plan();
        assertEquals(List.of(3L, 2L, 1L), p.requests());
        assertEquals(List.of(102L, 111L, 101L, 109L, 109L, 110L), p.locations());
    }

    @Test
    void everyRequestOfOneUserIsPlannedFirstComeFirstServed() {
        List<ServiceRequest> reqs = new ArrayList<>(List.of(PATIENT, NURSE));
        reqs.add(new ServiceRequest(4, "deliverMedicine", "n01", "p03", "drugStore", "vipCabin"));
        reqs.add(new ServiceRequest(5, "guidePatient", "n01", "p01", "receptionRoom", "intensiveCareUnit"));
        planner.setRequests(reqs);
        ServicePlan p = planner.plan();
        assertEquals(List.of(2L, 4L, 5L, 1L), p.requests());
        assertEquals(8, p.locations().size());
    }

    @Test
    void unknownUserOrPlaceIsRefusedByTheKnowledgeBaseWithAReason() {
        planner.setRequests(List.of(NURSE, new ServiceRequest(7, "guidePatient", "x99", "p03", "nursesRoom", "vipCabin"),
                new ServiceRequest(8, "guidePatient", "d01", "p03", "kitchen", "vipCabin")));
        assertNull(planner.invalidReason(2));
        String who = planner.invalidReason(7);
        String where = planner.invalidReason(8);
        assertNotNull(who);
        assertNotNull(where);
        assertTrue(who.contains("x99"), who);
        assertTrue(where.contains("kitchen"), where);
        ServicePlan p = planner.plan();
        assertEquals(List.of(2L), p.requests(), "the valid request is still planned");
        assertEquals(2, p.refused().size());
    }

    @Test
    void locationNamesMapToTheThesisIds() {
        assertEquals(101, planner.locationId("nursesRoom"));
        assertEquals(111, planner.locationId("vipCabin"));
        assertEquals(1003, planner.locationId("hospitalExit"));
        assertEquals(-1, planner.locationId("kitchen"));
    }

    @Test
    void aPatientMayNotOrderMedicineAndAnUnknownServiceIsNamed() {
        planner.setRequests(List.of(NURSE, new ServiceRequest(5, "deliverMedicine", "p02", "p03", "drugStore", "vipCabin"),
                new ServiceRequest(6, "flyAway", "d01", "p03", "nursesRoom", "vipCabin")));
        String patient = planner.invalidReason(5);
        String service = planner.invalidReason(6);
        assertNotNull(patient);
        assertTrue(patient.contains("may not request deliverMedicine"), patient);
        assertTrue(service.contains("unknown service 'flyAway'"), service);
        assertEquals(List.of(2L), planner.plan().requests());
    }
}
