package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.setting.PolicySetting;
import kbh.sim.SimWorld;
import kbh.testing.SimSteps;
import kbh.util.KbhHome;
import kbh.util.Timeline;
import kbh.world.WorldModel;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** The Executive Supervisor with the hospital setting, its real threads, Policy-Base and simulated world. */
@Timeout(120)
class ExecutiveSupervisorTest {
    private ExecutiveSupervisor es;
    private Controller controller;

    @BeforeEach
    void start() {
        HospitalPlanner planner = new HospitalPlanner(new KBPlanner(KbhHome.policyBase("hospital"),
                KBPlanner.DEFAULT_TIME_LIMIT));
        WorldModel world = WorldModel.load(KbhHome.worlds().resolve("hospital.world"));
        controller = new Controller(new SimWorld(world, false));
        es = new ExecutiveSupervisor(new PolicySetting(planner.kb(), world), controller, new Timeline());
        es.activate();
    }

    @AfterEach
    void stop() {
        es.shutdown();
        assertEquals(SupervisorState.IDLE, es.state());
    }

    @Test
    void badRequestsGetThePolicyBasesReasonAndNothingQueuedIsLost() {
        Ack ok = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
        assertTrue(ok.accepted(), ok.message());
        Ack[] bad = {
            es.submit(new RequestForm("n01", "", "p02", "nursesRoom", "femaleWard")).join(),
            es.submit(new RequestForm("n01", "fetchCoffee", "p02", "nursesRoom", "femaleWard")).join(),
            es.submit(new RequestForm("n01", "guidePatient", "p02", "kitchen", "femaleWard")).join(),
            es.submit(new RequestForm("x99", "guidePatient", "p02", "nursesRoom", "femaleWard")).join(),
            es.submit(new RequestForm("p02", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join(),
            es.submit(new RequestForm("n01", "deliverMedicine", "n01", "nursesRoom", "femaleWard")).join(),
        };
        assertTrue(bad[0].message().contains("service type"), bad[0].message());
        assertEquals("unknown service 'fetchCoffee': the robot provides guidePatient, deliverMedicine, provideInfo,"
                + " deliverObject", bad[1].message(), "the Policy-Base's sentence, its list from service/1");
        assertTrue(bad[2].message().contains("unknown location 'kitchen'"), bad[2].message());
        // Asked at the door: the access policy knows nobody x99, and says so before the planner is asked.
        assertTrue(bad[3].message().contains("x99 may not request guidePatient for p02: the Policy-Base gives this"
                + " user no role"), bad[3].message());
        assertEquals(Ack.Kind.ACCESS, bad[3].kind());
        assertTrue(bad[4].message().contains("may not request deliverMedicine"), bad[4].message());
        assertTrue(bad[5].message().contains("is for a patient"), bad[5].message());
        for (Ack a : bad) {
            assertFalse(a.accepted());
        }
        assertEquals(List.of(ok.requestId()), es.currentPlan().order());
        assertEquals(1, es.requests().outstanding().size());
    }

    @Test
    void thePlanShownIsTheVisitsDrivenToTheLocationIdsOfServicePlan() {
        Ack a = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
        Ack b = es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join();
        assertEquals(List.of(b.requestId(), a.requestId()), es.currentPlan().order(), "the doctor first");
        List<String> planned = es.visitsAhead().stream().map(v -> v.place()).toList();
        assertEquals(List.of("doctorsRoom", "vipCabin", "nursesRoom", "femaleWard"), planned);
        es.startService().join();
        SimSteps.within(controller, 200_000, "both requests served",
                () -> es.requests().outstanding().isEmpty());
        List<String> driven = new ArrayList<>();
        for (Timeline.Event e : es.timeline().events()) {
            if (e.kind().word().equals("leg")) {
                driven.add(e.text().replaceAll("Target location #\\d+ is (.*) \\((\\d+)\\):.*", "$2"));
            }
        }
        assertEquals(List.of("102", "111", "101", "109"), driven, "service_plan/1's ids: " + driven);
    }

    @Test
    void eachRequestGoesThroughOneLifecycleOnceAndItsListenersHearEveryStep() {
        Map<Long, List<RequestManager.Status>> heard = new HashMap<>();
        es.onRequestChange(e -> heard.computeIfAbsent(e.request().id(), id -> new ArrayList<>()).add(e.status()));
        Ack a = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
        Ack b = es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join();
        assertEquals(RequestManager.Status.ACCEPTED, es.requests().entry(a.requestId()).status());
        es.schedule().join();
        assertEquals(RequestManager.Status.SCHEDULED, es.requests().entry(a.requestId()).status(), "a plan was shown");
        RequestManager.View before = es.requests();
        es.startService().join();
        SimSteps.within(controller, 200_000, "the doctor's request is in service",
                () -> es.requests().entry(b.requestId()).status() == RequestManager.Status.IN_SERVICE);
        assertEquals(RequestManager.Status.SCHEDULED, es.requests().entry(a.requestId()).status(), "served second");
        assertEquals(RequestManager.Status.SCHEDULED, before.entry(b.requestId()).status(), "a view is a snapshot");
        SimSteps.within(controller, 200_000, "both requests served", () -> es.requests().outstanding().isEmpty());
        List<RequestManager.Status> lifecycle = List.of(RequestManager.Status.ACCEPTED,
                RequestManager.Status.SCHEDULED, RequestManager.Status.IN_SERVICE, RequestManager.Status.COMPLETED);
        assertEquals(lifecycle, heard.get(a.requestId()));
        assertEquals(lifecycle, heard.get(b.requestId()));
    }

    @Test
    void brakeHaltsTheRobotAndReleaseResumes() {
        es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join();
        // Started on the robot controller thread, between two steps: the leg cannot end before the test looks.
        SimSteps.within(controller, 20_000, "the robot starts, drives, and brakes", () -> es.startService().join(),
                () -> es.robot().v() > 0.3 && es.brake("test").join());
        assertEquals(SupervisorState.BRAKED, es.state());
        SimSteps.within(controller, 100, "two steps pass while braked", () -> true);
        SimSteps.within(controller, 2, "halted from the step after the brake", () -> es.robot().v() == 0.0);
        assertTrue(es.release("test").join());
        assertEquals(SupervisorState.IN_SERVICE, es.state());
        SimSteps.within(controller, 20_000, "the robot drives on after release", () -> es.robot().v() > 0.1);
    }

    @Test
    void aShutDownMidLegEndsTheLegAndItIsRemembered() {
        Ack guide = es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join();
        // Braked between two steps on the robot controller thread: it stands mid-leg when the shut-down comes.
        SimSteps.within(controller, 20_000, "the robot drives for the doctor's request, and brakes",
                () -> es.startService().join(), () -> es.robot().v() > 0.3 && es.brake("test").join());
        es.shutdown();
        assertEquals(null, es.baseHolder(), "nothing holds the drive base once the supervisor is shut down");
        List<kbh.memory.Experience.Leg> legs = es.memory().stm().experiences().stream()
                .filter(x -> x.requestId() == guide.requestId()).flatMap(x -> x.legs().stream()).toList();
        assertEquals(1, legs.size(), "the leg the shut-down aborted is on record: " + legs);
        assertEquals("aborted", legs.get(0).outcome());
    }

    @Test
    void aUserMayWithdrawOnlyWhatTheCancellationPolicyLets() {
        Ack nurse = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
        assertEquals(CancelResult.NOT_ALLOWED, es.cancel(nurse.requestId(), "p03").join(), "another patient may not");
        assertEquals(CancelResult.CANCELLED, es.cancel(nurse.requestId(), "d01").join(), "a doctor may");
        assertEquals(CancelResult.NOT_OUTSTANDING, es.cancel(nurse.requestId(), "d01").join());
        assertEquals(CancelResult.UNKNOWN, es.cancel(99, "d01").join());
        assertTrue(es.visitsAhead().isEmpty(), "a cancelled request leaves the plan");
    }

    @Test
    void cancellingTheRequestBeingDrivenForStopsThatLegAndTheNextIsServed() {
        Ack guide = es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join();
        Ack medicine = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
        CancelResult[] cancel = new CancelResult[1];
        SimSteps.within(controller, 20_000, "driving for the doctor's request, then cancelled",
                () -> es.startService().join(), () -> {
            if (es.servingRequest() == null || es.servingRequest() != guide.requestId()
                    || es.robot().v() < 0.3) {
                return false;
            }
            cancel[0] = es.cancel(guide.requestId(), "d01").join();
            return true;
        });
        assertEquals(CancelResult.CANCELLED, cancel[0]);
        SimSteps.within(controller, 200_000, "the nurse's request is served",
                () -> !es.requests().isOutstanding(medicine.requestId()));
        assertEquals(RequestManager.Status.COMPLETED, statusOf(medicine.requestId()));
        List<String> tasksDone = new ArrayList<>();
        for (Timeline.Event e : es.timeline().events()) {
            if (e.kind().word().equals("task")) {
                tasksDone.add(e.requestId() + " " + e.text());
            }
        }
        assertEquals(List.of(medicine.requestId() + " At nursesRoom: take the medicine from n01",
                medicine.requestId() + " At femaleWard: hand the medicine to p02"), tasksDone,
                "the cancelled leg was not finished, and the nurse's legs were all driven");
    }

    @Test
    void stressHundredsOfRequestsFromSeveralThreadsAreEachServedOnceOrRefused() throws Exception {
        String[] users = {"d01", "n01", "p01", "p02", "p03", "x99"};
        String[][] legs = {{"nursesRoom", "westCorridorRight"}, {"westCorridorRight", "nursesRoom"},
            {"westCorridorRight", "westCorridorMiddle"}, {"nursesRoom", "nowhere"}};
        ConcurrentLinkedQueue<Ack> acks = new ConcurrentLinkedQueue<>();
        List<Thread> threads = new ArrayList<>();
        es.startService().join();
        for (int t = 0; t < 4; t++) {
            int seed = t;
            threads.add(new Thread(() -> {
                List<CompletableFuture<Ack>> mine = new ArrayList<>();
                for (int i = 0; i < 60; i++) {
                    String[] leg = legs[(i + seed) % legs.length];
                    mine.add(es.submit(new RequestForm(users[(i * 7 + seed) % users.length], "provideInfo", "p01",
                            leg[0], leg[1])));
                }
                mine.forEach(f -> acks.add(f.join()));
            }, "client-" + t));
        }
        threads.forEach(Thread::start);
        for (Thread th : threads) {
            th.join();
        }
        assertEquals(240, acks.size());
        SimSteps.within(controller, 5_000_000, "every accepted request is served",
                () -> es.requests().outstanding().isEmpty());
        Map<Long, Integer> starts = new HashMap<>();
        for (Timeline.Event e : es.timeline().events()) {
            if (e.kind().word().equals("service_started")) {
                starts.merge(e.requestId(), 1, Integer::sum);
            }
        }
        int accepted = 0;
        for (Ack a : acks) {
            if (a.accepted()) {
                accepted++;
                assertEquals(1, starts.getOrDefault(a.requestId(), 0), "request " + a.requestId() + " served once");
                assertEquals(RequestManager.Status.COMPLETED, statusOf(a.requestId()), "request " + a.requestId()
                        + ": " + es.requests().entry(a.requestId()).reason());
            } else {
                assertNotNull(a.message());
                // The same few requests are asked again and again: while one is outstanding, its repeats are
                // duplicates (the Policy-Base's duplicate_request/2); the others name their unknown place or user.
                assertTrue(a.message().contains("asks for this already") || a.message().contains("'nowhere'")
                        || a.message().contains("x99 may not request"), a.message());
            }
        }
        // The first of each different valid request (a known user, a known place) has no outstanding repeat, so at
        // least that many are accepted; how many repeats come after an earlier one was served depends on timing.
        java.util.Set<String> distinctValid = new java.util.HashSet<>();
        for (int t = 0; t < 4; t++) {
            for (int i = 0; i < 60; i++) {
                String user = users[(i * 7 + t) % users.length];
                String[] leg = legs[(i + t) % legs.length];
                if (!user.equals("x99") && !leg[1].equals("nowhere")) {
                    distinctValid.add(user + " " + leg[0] + " " + leg[1]);
                }
            }
        }
        assertTrue(accepted >= distinctValid.size(), "each different valid request is accepted at least once: "
                + accepted + " of " + distinctValid.size());
        assertEquals(accepted, starts.size(), "no service ran that was not accepted");
    }

    private RequestManager.Status statusOf(long id) {
        return es.requests().all().stream().filter(e -> e.request().id() == id).findFirst().orElseThrow().status();
    }
}
