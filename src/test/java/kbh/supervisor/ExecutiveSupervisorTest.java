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
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import kbh.cli.KbhHome;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.sim.SimWorld;
import kbh.world.WorldModel;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The Executive Supervisor with its real threads, Policy-Base and simulated world. */
class ExecutiveSupervisorTest {
    private ExecutiveSupervisor es;
    private Controller controller;

    @BeforeEach
    void start() {
        HospitalPlanner planner = new HospitalPlanner(new KBPlanner(KbhHome.policyBase("hospital"),
                KBPlanner.DEFAULT_TIME_LIMIT));
        planner.setRequests(List.of());
        WorldModel world = WorldModel.load(KbhHome.worlds().resolve("hospital.world"));
        controller = new Controller(new SimWorld(world, false));
        es = new ExecutiveSupervisor(planner, controller, world.findPlace("nursesRoom").orElseThrow(), new Timeline());
        es.activate();
    }

    @AfterEach
    void stop() {
        es.shutdown();
        assertEquals(SupervisorState.IDLE, es.state());
    }

    @Test
    void badRequestsGetAReasonAndNothingQueuedIsLost() {
        Ack ok = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
        assertTrue(ok.accepted(), ok.message());
        Ack[] bad = {
            es.submit(new RequestForm("n01", "", "p02", "nursesRoom", "femaleWard")).join(),
            es.submit(new RequestForm("n01", "fetchCoffee", "p02", "nursesRoom", "femaleWard")).join(),
            es.submit(new RequestForm("n01", "guidePatient", "p02", "kitchen", "femaleWard")).join(),
            es.submit(new RequestForm("x99", "guidePatient", "p02", "nursesRoom", "femaleWard")).join(),
        };
        assertTrue(bad[0].message().contains("service type"), bad[0].message());
        assertTrue(bad[1].message().contains("fetchCoffee"), bad[1].message());
        assertTrue(bad[2].message().contains("kitchen"), bad[2].message());
        assertTrue(bad[3].message().contains("x99"), bad[3].message());
        for (Ack a : bad) {
            assertFalse(a.accepted());
        }
        assertEquals(List.of(ok.requestId()), es.currentPlan().requests());
        assertEquals(1, es.requests().outstanding().size());
    }

    @Test
    void brakeHaltsTheRobotAndReleaseResumes() throws InterruptedException {
        es.submit(new RequestForm("d01", "guidePatient", "p03", "doctorsRoom", "vipCabin")).join();
        es.startService();
        waitUntil(() -> es.robot().v() > 0.3, "the robot drives");
        assertTrue(es.brake("test").join());
        assertEquals(SupervisorState.BRAKED, es.state());
        double t = es.robot().time();
        waitUntil(() -> es.robot().time() > t + 2 * SimWorld.DT, "simulated time passes while braked");
        assertEquals(0.0, es.robot().v(), 1e-9, "halted from the step after the brake");
        assertTrue(es.release("test").join());
        assertEquals(SupervisorState.IN_SERVICE, es.state());
        waitUntil(() -> es.robot().v() > 0.1, "the robot drives on after release");
    }

    @Test
    void stressHundredsOfRequestsFromSeveralThreadsAreEachServedOnceOrRefused() throws Exception {
        String[] users = {"d01", "n01", "p01", "p02", "p03", "x99"};
        String[][] legs = {{"nursesRoom", "westCorridorRight"}, {"westCorridorRight", "nursesRoom"},
            {"nursesRoom", "nursesRoom"}, {"nursesRoom", "nowhere"}};
        ConcurrentLinkedQueue<Ack> acks = new ConcurrentLinkedQueue<>();
        List<Thread> threads = new ArrayList<>();
        es.startService();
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
        CountDownLatch idle = new CountDownLatch(1);
        es.onIdleAtStart(() -> {
            if (es.requests().outstanding().isEmpty()) {
                idle.countDown();
            }
        });
        assertTrue(idle.await(120, TimeUnit.SECONDS), "every accepted request is served");
        Map<Long, Integer> completions = new HashMap<>();
        for (Timeline.Event e : es.timeline().events()) {
            if (e.kind().equals("service_started")) {
                long id = Long.parseLong(e.text().replaceAll(".*'s request (\\d+) .*", "$1"));
                completions.merge(id, 1, Integer::sum);
            }
        }
        int accepted = 0;
        for (Ack a : acks) {
            if (a.accepted()) {
                accepted++;
                assertEquals(1, completions.getOrDefault(a.requestId(), 0), "request " + a.requestId() + " served once");
                assertEquals(RequestManager.Status.COMPLETED, statusOf(a.requestId()));
            } else {
                assertNotNull(a.message());
                assertFalse(a.message().isBlank());
            }
        }
        assertTrue(accepted > 100, "most requests are valid: " + accepted);
        assertEquals(accepted, completions.size(), "no service ran that was not accepted");
    }

    private RequestManager.Status statusOf(long id) {
        return es.requests().all().stream().filter(e -> e.request().id() == id).findFirst().orElseThrow().status();
    }

    private static void waitUntil(java.util.function.BooleanSupplier c, String what) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (!c.getAsBoolean()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out waiting: " + what);
            }
            Thread.sleep(1);
        }
    }
}
