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
import kbh.cli.KbhHome;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The thesis's office cases of section 5.2.4 planned through JPL by the
 * bundled Policy-Base. Expected answers follow the policy text and the
 * modules; where the thesis printed something else, PORTING.md says why.
 */
class OfficePlannerTest {
    private OfficePlanner planner;

    @BeforeEach
    void load() {
        planner = new OfficePlanner(new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT));
    }

    private DeliveryPlan planCase(String name) {
        planner.setObjects(DeliveryObject.read(KbhHome.get().resolve("src/main/prolog/cases/office_case" + name + ".P")));
        return planner.plan();
    }

    private static DeliveryObject obj(long id, String rcvr, boolean confid, boolean urgent) {
        return new DeliveryObject(id, "Mail", rcvr, confid, urgent);
    }

    @Test
    void case1aManyConfidentialReceiversIsRefused() {
        DeliveryPlan p = planCase("1a");
        assertFalse(p.valid());
        assertEquals(List.of("ali", "kim", "lee"), p.confidentialReceivers());
        assertTrue(p.thesisText().contains("Too many confidential receivers: [ali,kim,lee]"), p.thesisText());
    }

    @Test
    void case1bConfidentialObjectsToOneReceiver() {
        DeliveryPlan p = planCase("1b");
        assertTrue(p.valid());
        assertEquals(List.of("kim"), p.persons());
        assertEquals(List.of(8408L), p.locations());
    }

    @Test
    void case2UrgentObjectsBySeniority() {
        DeliveryPlan p = planCase("2");
        // Director first; Sr. Res. Scientists by start date (lee 200403 before kim 200407);
        // Res. Scientists by start date (park 199103 before smith 199903).
        assertEquals(List.of("ali", "lee", "kim", "park", "smith"), p.persons());
        assertEquals(List.of(8406L, 8408L, 8410L), p.locations());
    }

    @Test
    void case3ConfidentialReceiverComesFirst() {
        DeliveryPlan p = planCase("3");
        // Policy text: the confidential receiver heads the list, then urgent by seniority, then regular by room.
        assertEquals(List.of("lee", "ali", "kim", "park", "smith"), p.persons());
        assertEquals(List.of(8408L, 8406L, 8410L), p.locations());
    }

    @Test
    void twoConfidentialReceiversAreRefusedWhateverElseTheRequestHolds() {
        planner.setObjects(List.of(obj(1, "ali", false, true), obj(2, "kim", true, false), obj(3, "park", false, false),
                obj(4, "smith", true, true), obj(5, "lee", false, true)));
        DeliveryPlan p = planner.plan();
        assertFalse(p.valid());
        assertEquals(List.of("kim", "smith"), p.confidentialReceivers());
        assertTrue(p.toJson().startsWith("{\"valid\":false"), p.toJson());
    }

    @Test
    void unknownReceiverIsRefusedByName() {
        planner.setObjects(List.of(obj(1, "ali", false, true), obj(2, "zed", false, false)));
        DeliveryPlan p = planner.plan();
        assertFalse(p.valid());
        assertTrue(p.reason().contains("zed (object 2)"), p.reason());
    }

    @Test
    void personsFromCsvChangeTheOrder(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("persons.csv");
        Files.writeString(csv, "id,name,designation,start_date,room,attendance\n"
                + "ali,A. Ali,Res. Scientist,200404,8410,Present\n"
                + "kim,B. Kim,Director,200407,8406,Present\n");
        planner.setPersons(Person.read(csv));
        planner.setObjects(List.of(obj(1, "ali", false, true), obj(2, "kim", false, true)));
        DeliveryPlan p = planner.plan();
        assertEquals(List.of("kim", "ali"), p.persons());
        assertEquals(List.of(8406L, 8410L), p.locations());
    }

    @Test
    void anotherPolicyDirectoryGivesOtherBehaviourWithoutRecompiling(@TempDir Path dir) throws IOException {
        Path kb = copyOffice(dir);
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

    @Test
    void brokenPolicyFileFailsAtStartWithFileAndLine(@TempDir Path dir) throws IOException {
        Path kb = copyOffice(dir);
        Path senior = kb.resolve("senior.P");
        Files.writeString(senior, Files.readString(senior) + "\nrank(SId, 9) :- person(SId,_,_,_,_,_)), oops.\n");
        PolicyLoadException e = assertThrows(PolicyLoadException.class,
                () -> new KBPlanner(kb, KBPlanner.DEFAULT_TIME_LIMIT));
        assertTrue(e.getMessage().contains("senior.P:"), e.getMessage());
    }

    @Test
    void missingPolicyFolderIsNamed() {
        PolicyLoadException e = assertThrows(PolicyLoadException.class,
                () -> new KBPlanner(Path.of("/no/such/kb"), KBPlanner.DEFAULT_TIME_LIMIT));
        assertTrue(e.getMessage().contains("/no/such/kb"), e.getMessage());
    }

    @Test
    void aPolicyThatRunsTooLongIsStoppedAndTheLastGoodPlanStays(@TempDir Path dir) throws IOException {
        Path kb = copyOffice(dir);
        OfficePlanner slow = new OfficePlanner(new KBPlanner(kb, Duration.ofMillis(300)));
        slow.setObjects(List.of(obj(1, "ali", false, true)));
        DeliveryPlan good = slow.plan();
        assertTrue(good.valid());
        // A person whose designation makes the administrator's extra rank rule loop forever.
        Path senior = kb.resolve("senior.P");
        Files.writeString(senior, Files.readString(senior)
                + "\nrank(SId, 7) :- person(SId,_,'Looper',_,_,_), repeat, fail.\n");
        OfficePlanner looping = new OfficePlanner(new KBPlanner(kb, Duration.ofMillis(300)));
        looping.setPersons(List.of(new Person("ali", "A. Ali", "Looper", 200404, 8406, "Present"),
                new Person("kim", "B. Kim", "Director", 200407, 8408, "Present")));
        looping.setObjects(List.of(obj(1, "ali", false, true)));
        DeliveryPlan first = looping.plan();
        assertTrue(first.valid(), "one urgent receiver needs no seniority comparison");
        looping.setObjects(List.of(obj(1, "ali", false, true), obj(2, "kim", false, true)));
        PlannerTimeoutException e = assertThrows(PlannerTimeoutException.class, looping::plan);
        assertTrue(e.getMessage().contains("300 ms"), e.getMessage());
        assertSame(first, looping.lastGoodPlan());
    }

    private static Path copyOffice(Path dir) throws IOException {
        Path kb = dir.resolve("office");
        Files.createDirectories(kb);
        try (var files = Files.list(KbhHome.policyBase("office"))) {
            for (Path f : files.filter(f -> f.toString().endsWith(".P")).toList()) {
                Files.copy(f, kb.resolve(f.getFileName()));
            }
        }
        return kb;
    }
}
