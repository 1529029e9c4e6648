package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import kbh.cli.KbhHome;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.OfficePlanner;
import kbh.service.MissionResult;
import kbh.sim.SimWorld;
import kbh.world.WorldModel;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The office's Executive Supervisor with its real threads, Policy-Base and simulated world. */
class OfficeSupervisorTest {
    private OfficeSupervisor es;
    private Controller controller;
    private final Timeline timeline = new Timeline();

    @BeforeEach
    void start() {
        OfficePlanner planner = new OfficePlanner(new KBPlanner(KbhHome.policyBase("office"),
                KBPlanner.DEFAULT_TIME_LIMIT));
        WorldModel world = WorldModel.load(KbhHome.worlds().resolve("office.world"));
        controller = new Controller(new SimWorld(world, false));
        es = new OfficeSupervisor(planner, controller, timeline);
        es.activate();
    }

    @AfterEach
    void stop() {
        es.shutdown();
        assertEquals(SupervisorState.IDLE, es.state());
    }

    @Test
    void brakeHaltsTheRoundAndReleaseResumesIt() throws InterruptedException {
        assertEquals(1, es.request(new DeliveryObject(1, "Mail", "kim", false, true)).join());
        CountDownLatch done = new CountDownLatch(1);
        MissionResult[] result = new MissionResult[1];
        assertTrue(es.schedule().join().valid());
        assertEquals(1, es.startRound(r -> {
            result[0] = r;
            done.countDown();
        }).size());
        waitUntil(() -> es.robot().v() > 0.3, "the robot drives");
        assertTrue(es.brake("test").join());
        assertEquals(SupervisorState.BRAKED, es.state());
        assertFalse(es.brake("again").join(), "a second brake is refused: the supervisor is not in service");
        double t = es.robot().time();
        waitUntil(() -> es.robot().time() > t + 2 * SimWorld.DT, "simulated time passes while braked");
        assertEquals(0.0, es.robot().v(), 1e-9, "halted from the step after the brake");
        assertTrue(es.release("test").join());
        assertEquals(SupervisorState.IN_SERVICE, es.state());
        waitUntil(() -> es.robot().v() > 0.1, "the robot drives on after release");
        assertTrue(done.await(60, TimeUnit.SECONDS), "the round ends");
        assertEquals(List.of("object 1 (Mail for kim, urgent): delivered"), result[0].report());
        assertTrue(es.waiting().isEmpty());
        List<String> kinds = timeline.events().stream().map(Timeline.Event::kind).toList();
        assertTrue(kinds.indexOf("braked") < kinds.indexOf("released"), kinds.toString());
        assertTrue(kinds.indexOf("released") < kinds.indexOf("delivered"), kinds.toString());
    }

    @Test
    void shutdownInServiceGoesThroughBrakedToIdleAndHaltsTheRobot() {
        assertEquals(SupervisorState.IN_SERVICE, es.state());
        es.shutdown();
        assertEquals(SupervisorState.IDLE, es.state());
        assertTrue(controller.isEmergencyStopped(), "the robot was braked before the system went off");
        List<Timeline.Event> events = timeline.events();
        assertEquals("shutdown", events.get(events.size() - 1).kind());
        assertTrue(events.get(events.size() - 1).text().contains("through BRAKED to IDLE"));
        assertEquals(-1, es.request(new DeliveryObject(9, "Mail", "kim", false, false)).join(),
                "a request after shut-down is answered, not taken");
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
