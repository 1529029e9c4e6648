package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.office.OfficePlanner;
import kbh.service.ExecutivePlan;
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

/** The one Executive Supervisor with the office setting: rounds of deliverObject services. */
@Timeout(120)
class OfficeRoundTest {
    private ExecutiveSupervisor es;
    private Controller controller;
    private final Timeline timeline = new Timeline();

    @BeforeEach
    void start() {
        OfficePlanner planner = new OfficePlanner(new KBPlanner(KbhHome.policyBase("office"),
                KBPlanner.DEFAULT_TIME_LIMIT));
        WorldModel world = WorldModel.load(KbhHome.worlds().resolve("office.world"));
        controller = new Controller(new SimWorld(world, false));
        es = new ExecutiveSupervisor(new PolicySetting(planner.kb(), world), controller, timeline);
        es.activate();
    }

    @AfterEach
    void stop() {
        es.shutdown();
        assertEquals(SupervisorState.IDLE, es.state());
    }

    private Ack object(String category, String receiver, boolean confidential, boolean urgent) {
        return es.submit(new RequestForm("secretary", "deliverObject", receiver,
                new Request.Item(category, confidential, urgent))).join();
    }

    @Test
    void theVisitsPrintedAreTheVisitsDrivenAndARoomOnTheWayIsVisitedOnce() {
        assertTrue(object("Mail", "lee", false, true).accepted());
        assertTrue(object("Fax", "park", false, true).accepted());
        assertTrue(object("Notes", "kim", false, false).accepted());
        ExecutivePlan plan = es.schedule().join();
        List<String> planned = plan.visits().stream().map(v -> v.place()).toList();
        assertEquals(List.of("8408", "8410"), planned, "kim's regular notes go with lee's urgent mail: " + plan.summary());
        assertTrue(plan.summary().contains("locations [8408, 8410]"), plan.summary());
        assertNull(es.startService().join());
        SimSteps.within(controller, 200_000, "the round ends at the desk",
                () -> es.visitsAhead().isEmpty() && es.roundRequests().isEmpty());
        List<String> driven = new ArrayList<>();
        for (Timeline.Event e : timeline.events()) {
            if (e.kind().word().equals("leg") && e.text().startsWith("Going to Room ")) {
                driven.add(e.text().substring("Going to Room ".length()));
            }
        }
        assertEquals(planned, driven, "the robot drove exactly the planned visits");
        assertEquals(3, es.requests().all().stream().filter(e -> e.status() == RequestManager.Status.COMPLETED).count());
    }

    @Test
    void cancellingEveryObjectOfTheVisitUnderWayStopsThatLeg() {
        Ack fax = object("Fax", "lee", true, false);
        Ack mail = object("Mail", "lee", true, false);
        Ack notes = object("Notes", "ali", false, true);
        SimSteps.within(controller, 20_000, "on the way to lee, both of lee's objects are withdrawn",
                () -> assertNull(es.startService().join()), () -> {
            if (es.robot().v() < 0.3) {
                return false;
            }
            assertEquals(CancelResult.CANCELLED, es.cancel(fax.requestId(), "secretary").join());
            assertEquals(CancelResult.CANCELLED, es.cancel(mail.requestId(), "secretary").join());
            return true;
        });
        assertEquals(List.of("8406"), es.visitsAhead().stream().map(v -> v.place()).toList());
        SimSteps.within(controller, 200_000, "the round ends", () -> es.roundRequests().isEmpty());
        List<String> arrived = new ArrayList<>();
        for (Timeline.Event e : timeline.events()) {
            if (e.kind().word().equals("arrived")) {
                arrived.add(e.text());
            }
        }
        assertEquals(1, arrived.size(), arrived.toString());
        assertTrue(arrived.get(0).startsWith("Arrived at Room 8406"), "the robot did not finish the leg to lee: " + arrived);
        assertEquals(RequestManager.Status.COMPLETED, es.requests().all().get(2).status());
        assertEquals(notes.requestId(), es.requests().all().get(2).request().id());
    }

    @Test
    void cancellingOneOfTwoObjectsOfAVisitLetsTheRobotServeTheOther() {
        Ack mail = object("Mail", "lee", false, false);
        Ack notes = object("Notes", "kim", false, false);
        SimSteps.within(controller, 20_000, "on the way, kim's notes are withdrawn", () -> {
            assertNull(es.startService().join());
            assertEquals(1, es.visitsAhead().size(), "lee and kim share Room 8408: one visit");
        }, () -> es.robot().v() > 0.3 && es.cancel(notes.requestId(), "secretary").join() == CancelResult.CANCELLED);
        SimSteps.within(controller, 200_000, "the round ends", () -> !es.requests().isOutstanding(mail.requestId())
                && es.visitsAhead().isEmpty());
        assertEquals(RequestManager.Status.COMPLETED, es.requests().all().get(0).status());
        long legs = timeline.events().stream().filter(e -> e.kind().word().equals("leg")
                && e.text().equals("Going to Room 8408")).count();
        assertEquals(1, legs, "one leg to 8408, driven once: " + timeline.events());
    }

    @Test
    void noRoundStartsWhileTheRobotIsStillOnItsWayBack() {
        Ack first = object("Mail", "kim", false, true);
        String[] second = new String[1];
        SimSteps.within(controller, 20_000, "on the way, the only object is withdrawn and another is sent",
                () -> assertNull(es.startService().join()), () -> {
            if (es.robot().v() < 0.3) {
                return false;
            }
            es.cancel(first.requestId(), "secretary").join();
            object("Fax", "ali", false, false);
            second[0] = es.startService().join();
            return true;
        });
        assertEquals("the robot is out on a round; the office robot plans at its start point", second[0]);
        SimSteps.within(controller, 200_000, "back at the desk", () -> !es.roundUnderWay());
        assertNull(es.startService().join(), "back at the desk, the fax goes out");
    }

    @Test
    void brakeHaltsTheRoundAndReleaseResumesIt() {
        Ack a = object("Mail", "kim", false, true);
        assertEquals(1, a.requestId());
        assertTrue(es.schedule().join().valid());
        // Started and braked on the robot controller thread, between two steps: the round cannot end first.
        SimSteps.within(controller, 20_000, "the robot starts, drives, and brakes", () -> {
            assertNull(es.startService().join());
            assertEquals(List.of(1L), es.roundRequests());
        }, () -> es.robot().v() > 0.3 && es.brake("test").join());
        assertEquals(SupervisorState.BRAKED, es.state());
        assertFalse(es.brake("again").join(), "a second brake is refused: the supervisor is not in service");
        SimSteps.within(controller, 2, "halted from the step after the brake", () -> es.robot().v() == 0.0);
        assertTrue(es.release("test").join());
        assertEquals(SupervisorState.IN_SERVICE, es.state());
        SimSteps.within(controller, 20_000, "the robot drives on after release", () -> es.robot().v() > 0.1);
        SimSteps.within(controller, 200_000, "the round ends", () -> es.roundRequests().isEmpty());
        assertEquals("object 1 (Mail for kim, urgent): delivered", es.setting().words().report(es.requests().all().get(0)));
        List<String> kinds = timeline.events().stream().map(e -> e.kind().word()).toList();
        assertTrue(SimSteps.indexOf(kinds, "braked") < SimSteps.indexOf(kinds, "released"), kinds.toString());
        assertTrue(SimSteps.indexOf(kinds, "released") < SimSteps.indexOf(kinds, "delivered"), kinds.toString());
    }

    @Test
    void anObjectEnteredWhileTheRobotIsOutWaitsForTheNextRound() {
        object("Mail", "kim", false, true);
        Ack[] later = new Ack[1];
        String[] second = new String[1];
        List<Long> round = new ArrayList<>();
        // Between two physics steps, on the robot controller thread: the robot cannot move meanwhile.
        SimSteps.within(controller, 1, "start, then a second object and a second start", () -> {
            assertNull(es.startService().join(), "start plans the waiting objects itself");
            later[0] = object("Fax", "ali", false, false);
            round.addAll(es.roundRequests());
            second[0] = es.startService().join();
            return true;
        });
        assertTrue(later[0].accepted());
        assertEquals(List.of(1L), round, "the round under way is not changed");
        assertEquals("the robot is out on a round; the office robot plans at its start point", second[0]);
        SimSteps.within(controller, 200_000, "the first round ends", () -> es.roundRequests().isEmpty());
        assertEquals(List.of(later[0].requestId()), es.currentPlan().order(), "the fax waits, planned");
    }

    @Test
    void onlyTheSecretaryMayRequestAndWithdraw() {
        Ack kim = es.submit(new RequestForm("kim", "deliverObject", "ali", new Request.Item("Mail", false, false))).join();
        assertFalse(kim.accepted());
        // The door's access policy answers first, with its rule's name (the same sentence on every front-end).
        assertTrue(kim.message().contains("only the secretary may ask for deliveries (rule"
                + " access_policy:requester_may_request)"), kim.message());
        assertEquals(Ack.Kind.ACCESS, kim.kind());
        Ack a = object("Mail", "ali", false, false);
        assertEquals(CancelResult.NOT_ALLOWED, es.cancel(a.requestId(), "ali").join());
        assertEquals(CancelResult.CANCELLED, es.cancel(a.requestId(), "secretary").join());
        assertTrue(es.requests().outstanding().isEmpty());
    }

    @Test
    void shutdownInServiceGoesThroughBrakedToIdleAndHaltsTheRobot() {
        assertEquals(SupervisorState.IN_SERVICE, es.state());
        es.shutdown();
        assertEquals(SupervisorState.IDLE, es.state());
        assertTrue(controller.isEmergencyStopped(), "the robot was braked before the system went off");
        List<Timeline.Event> events = timeline.events();
        assertEquals("shutdown", events.get(events.size() - 1).kind().word());
        assertTrue(events.get(events.size() - 1).text().contains("through BRAKED to IDLE"));
        Ack after = object("Mail", "kim", false, false);
        assertFalse(after.accepted(), "a request after shut-down is answered, not taken");
    }
}
