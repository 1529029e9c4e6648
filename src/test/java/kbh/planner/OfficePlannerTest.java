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

    @Test
    void aGoalParsedOnceTakesNewArgumentsEachCall() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT);
        for (String room : new String[] {"8406", "8408", "8406"}) {
            var r = kb.once("findall(P, person_facts:person(P,_,_,_,?,_), L)",
                    new org.jpl7.Integer(Long.parseLong(room)));
            assertEquals(room.equals("8406") ? "[ali]" : "[kim,lee]", kbh.planner.Terms.strings(r.get("L")).toString()
                    .replace(" ", ""), room);
        }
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
        assertTrue(kbh.util.JsonOutput.line(p).startsWith("{\"valid\":false"), kbh.util.JsonOutput.line(p));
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
    void missingPolicyFolderIsNamed() {
        PolicyLoadException e = assertThrows(PolicyLoadException.class,
                () -> new KBPlanner(Path.of("/no/such/kb"), KBPlanner.DEFAULT_TIME_LIMIT));
        assertTrue(e.getMessage().contains("/no/such/kb"), e.getMessage());
    }

    @Test
    void anEmptyRequestIsRefused() {
        planner.setObjects(List.of());
        DeliveryPlan p = planner.plan();
        assertFalse(p.valid());
        assertTrue(p.reason().contains("Nothing to deliver"), p.reason());
    }

    @Test
    void aReceiverWhoseDesignationHasNoRankIsRefusedByName() {
        List<Person> people = new java.util.ArrayList<>(planner.persons());
        people.add(new Person("joe", "J. Doe", "Janitor", 201001, 8410, "Present"));
        planner.setPersons(people);
        planner.setObjects(List.of(obj(1, "ali", false, true), obj(2, "joe", false, true)));
        DeliveryPlan p = planner.plan();
        assertFalse(p.valid());
        assertTrue(p.reason().contains("joe ('Janitor')"), p.reason());
    }
}
