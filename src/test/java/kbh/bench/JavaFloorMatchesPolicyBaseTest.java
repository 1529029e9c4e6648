package kbh.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import kbh.util.KbhHome;
import kbh.planner.KBPlanner;
import kbh.planner.Terms;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import org.jpl7.Term;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The plain Java floor of the benchmark plans exactly what the office Policy-Base plans,
 * on generated knowledge bases: the same persons, rooms, urgent list and validity.
 */
class JavaFloorMatchesPolicyBaseTest {
    private static OfficePlanner office;

    @BeforeAll
    static void load() {
        office = new OfficePlanner(new KBPlanner(KbhHome.policyBase("office"), Duration.ofSeconds(30)));
    }

    private static void assertSamePlan(OfficeKb kb) {
        office.setPersons(kb.persons());
        office.setRooms(kb.rooms());
        office.setObjects(kb.objects());
        DeliveryPlan plan = office.plan();
        JavaFloorPlanner floor = new JavaFloorPlanner(kb);
        String where = kb.persons().size() + " persons, " + kb.objects().size() + " objects, "
                + kb.rooms().size() + " rooms";
        assertTrue(plan.valid(), where + ": " + plan.reason());
        assertTrue(floor.confidValid(), where);
        JavaFloorPlanner.Plan p = floor.plan();
        assertEquals(plan.persons(), p.persons(), where);
        assertEquals(plan.locations(), p.locations(), where);
        Map<String, Term> urgent = office.kb().once("policy_urgent_delivery:urgent_delivery_list(L)");
        assertEquals(Terms.strings(urgent.get("L")), floor.urgentList(), where);
        Map<String, Term> regular = office.kb().once("policy_regular_delivery:regular_delivery_list(L)");
        assertEquals(Terms.strings(regular.get("L")), floor.regularList(), where);
    }

    @Test
    void sameAsPolicyBaseOnGeneratedOffices() {
        for (int[] c : List.of(new int[] {17, 10, 3}, new int[] {50, 7, 3}, new int[] {100, 20, 3},
                new int[] {200, 37, 3}, new int[] {30, 100, 3}, new int[] {300, 120, 12})) {
            for (long seed = 1; seed <= 3; seed++) {
                assertSamePlan(OfficeKb.generate(c[0], c[1], c[2], seed));
            }
        }
    }

    @Test
    void invalidWhenTwoConfidentialReceivers() {
        OfficeKb kb = OfficeKb.generate(20, 10, 3, 7);
        List<kbh.planner.office.DeliveryObject> objs = new java.util.ArrayList<>(kb.objects());
        String other = kb.persons().stream().map(kbh.planner.office.Person::id)
                .filter(id -> !id.equals(objs.get(0).receiver())).findFirst().orElseThrow();
        objs.add(new kbh.planner.office.DeliveryObject(99, "Mail", other, true, false));
        OfficeKb two = new OfficeKb(kb.persons(), objs, kb.rooms());
        office.setPersons(two.persons());
        office.setRooms(two.rooms());
        office.setObjects(two.objects());
        assertEquals(false, office.plan().valid());
        assertEquals(false, new JavaFloorPlanner(two).confidValid());
    }

    @Test
    void generatorIsRepeatable() {
        assertEquals(OfficeKb.generate(100, 20, 3, 54), OfficeKb.generate(100, 20, 3, 54));
        OfficeKb kb = OfficeKb.generate(100, 1000, 3, 54);
        assertEquals(1, kb.objects().stream().filter(o -> o.confidential()).map(o -> o.receiver()).distinct().count());
        assertTrue(kb.objects().stream().anyMatch(o -> o.urgent()));
        assertTrue(kb.objects().stream().anyMatch(o -> !o.urgent() && !o.confidential()));
    }
}
