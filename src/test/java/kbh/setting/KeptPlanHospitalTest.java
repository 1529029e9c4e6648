package kbh.setting;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import kbh.util.KbhHome;
import kbh.planner.KBPlanner;
import kbh.planner.SettingContract;
import kbh.planner.SettingContract.Plan;
import kbh.planner.SettingContract.Req;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The plan kept as requests come and go gives plan/3's answer (issue 28): random arrival sequences with
 * cancellations and tasks done, on the hospital's Policy-Base, each plan compared with plan/3's plan of the same
 * requests; after a change of knowledge the entries are asked again; entries that disagree with plan/3 are given up.
 */
class KeptPlanHospitalTest {
    private static KBPlanner kb;
    private static SettingContract contract;
    /** Requests the hospital's intake accepts, distinct (the duplicate rule refuses a repeated one). */
    private static final List<Req> POOL = new ArrayList<>();

    @BeforeAll
    static void load() {
        kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        contract = new SettingContract(kb);
        String[] places = {"nursesRoom", "doctorsRoom", "drugStore", "receptionRoom", "intensiveCareUnit",
            "diagnosticLab", "femaleWard", "maleWard", "vipCabin"};
        String[] by = {"d01", "n01", "p01", "p02", "p03"};
        String[] services = {"deliverMedicine", "guidePatient", "provideInfo"};
        String[] patients = {"p01", "p02", "p03", "p04", "p05"};
        Random r = new Random(28);
        for (long id = 1; POOL.size() < 400; id++) {
            String from = places[r.nextInt(places.length)];
            String to = places[r.nextInt(places.length)];
            Req q = new Req(id, services[r.nextInt(3)], by[r.nextInt(by.length)], patients[r.nextInt(5)], from, to,
                    null);
            if (contract.intake(q, POOL).refusal() == null && !from.equals(to)) {
                POOL.add(q);
            } else {
                id--;
            }
        }
    }

    @Test
    void randomArrivalsCancellationsAndTasksDoneAreAlwaysPlannedAsPlan3Plans() {
        for (long seed = 1; seed <= 4; seed++) {
            KeptPlan kept = new KeptPlan(contract, kb::knowledgeVersion);
            Random r = new Random(seed);
            List<Req> outstanding = new ArrayList<>();
            Map<Long, Integer> done = new HashMap<>();
            List<Req> arriving = new ArrayList<>(POOL);
            java.util.Collections.shuffle(arriving, r); // ids arrive out of order too: the key, not arrival, decides
            for (int step = 0; step < 120; step++) {
                if (!outstanding.isEmpty() && r.nextInt(5) == 0) {
                    done.remove(outstanding.remove(r.nextInt(outstanding.size())).id());
                } else {
                    outstanding.add(arriving.remove(arriving.size() - 1));
                }
                if (!outstanding.isEmpty() && r.nextInt(4) == 0) {
                    done.put(outstanding.get(r.nextInt(outstanding.size())).id(), 1);
                }
                assertSamePlan(contract.plan(outstanding, done), kept.plan(outstanding, done),
                        "seed " + seed + ", step " + step);
            }
            assertNull(kept.givenUp(), "the hospital's key orders as its thesis sort does");
        }
    }

    @Test
    void aChangeOfKnowledgeHasTheEntriesAskedAgain() {
        KeptPlan kept = new KeptPlan(contract, kb::knowledgeVersion);
        List<Req> many = POOL.subList(0, 60);
        kept.plan(many, Map.of()); // compared and confirmed: from now on the entries plan alone
        try {
            setDesignation("p02", "Emergency Patient"); // p02's requests move ahead of the other patients'
            kb.knowledgeChanged();
            assertSamePlan(contract.plan(many, Map.of()), kept.plan(many, Map.of()), "after p02 became an emergency");
            assertNull(kept.givenUp());
        } finally {
            setDesignation("p02", "Regular Patient");
            kb.knowledgeChanged();
        }
    }

    @Test
    void entriesThatDisagreeWithPlan3AreGivenUpAndPlan3Answers() {
        KeptPlan kept = new KeptPlan(contract, kb::knowledgeVersion);
        List<Req> few = POOL.stream().filter(q -> q.by().equals("p02") || q.by().equals("p03")).limit(8).toList();
        kept.plan(few, Map.of());
        try {
            setDesignation("p02", "Emergency Patient"); // changed without saying so: the entries are stale
            Plan plan = kept.plan(few, Map.of());
            assertSamePlan(contract.plan(few, Map.of()), plan, "stale entries");
            assertNotNull(kept.givenUp(), "a plan of a few requests is compared, and the stale order found");
            assertSamePlan(contract.plan(POOL, Map.of()), kept.plan(POOL, Map.of()), "given up: plan/3 plans all");
        } finally {
            setDesignation("p02", "Regular Patient");
            kb.knowledgeChanged();
        }
    }

    @Test
    void aRequestWithoutAKeyHasThePlanMadeWholeAsPlan3MakesIt() {
        KeptPlan kept = new KeptPlan(contract, kb::knowledgeVersion);
        List<Req> many = new ArrayList<>(POOL.subList(0, 30));
        kept.plan(many, Map.of());
        // A requester the knowledge does not rank (a user removed while the request was outstanding).
        many.add(new Req(9999, "provideInfo", "nobody", "p03", "maleWard", "nursesRoom", null));
        assertSamePlan(contract.plan(many, Map.of()), kept.plan(many, Map.of()), "with a request plan/3 leaves out");
        assertNull(kept.givenUp(), "the kept plan is not given up for the run");
        many.remove(many.size() - 1);
        kb.knowledgeChanged(); // the next change of knowledge asks the entries again
        assertSamePlan(contract.plan(many, Map.of()), kept.plan(many, Map.of()), "after the change");
    }

    private static void setDesignation(String patient, String designation) {
        kb.holds("retract(user_facts:user(?, N, patient, _, R)), assertz(user_facts:user(?, N, patient, ?, R))",
                new org.jpl7.Atom(patient), new org.jpl7.Atom(patient), new org.jpl7.Atom(designation));
    }

    private static void assertSamePlan(Plan expected, Plan actual, String when) {
        assertEquals(expected.order(), actual.order(), when);
        assertEquals(expected.summary(), actual.summary(), when);
        assertEquals(visits(expected), visits(actual), when);
    }

    private static List<String> visits(Plan p) {
        return p.visits().stream().map(v -> v.placeId() + ":" + v.tasks().stream()
                .map(t -> t[0] + "/" + t[1]).toList()).toList();
    }
}
