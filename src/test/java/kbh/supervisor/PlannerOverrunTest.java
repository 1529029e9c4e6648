package kbh.supervisor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import kbh.util.KbhHome;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.hospital.HospitalPlanner;
import kbh.setting.PolicySetting;
import kbh.util.Timeline;
import kbh.sim.SimWorld;
import kbh.testing.PolicyBaseCopy;
import kbh.world.WorldModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A policy that runs past the planner's time limit: the new request is refused
 * with a message naming the limit, the plan in force stays, and the requests
 * already accepted are still served.
 */
class PlannerOverrunTest {
    @Test
    void anOverrunningPolicyRefusesTheNewRequestAndKeepsTheAcceptedOnes(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        // An administrator's new rank rule that never ends for trainee nurses.
        Path policy = kb.resolve("user_priority_policy.P");
        Files.writeString(policy, Files.readString(policy)
                + "\nuser_rank(UID, 205) :- user(UID,_,nurse,'Trainee Nurse',_), repeat, fail.\n");
        Path users = kb.resolve("user_facts.P");
        Files.writeString(users, Files.readString(users) + "\nuser(n02, 'T. Trainee', nurse, 'Trainee Nurse', nursesRoom).\n");

        HospitalPlanner planner = new HospitalPlanner(new KBPlanner(kb, Duration.ofMillis(300)));
        WorldModel world = WorldModel.load(KbhHome.worlds().resolve("hospital.world"));
        Controller controller = new Controller(new SimWorld(world, false));
        ExecutiveSupervisor es = new ExecutiveSupervisor(new PolicySetting(planner.kb(), world), controller,
                new Timeline());
        es.activate();
        try {
            Ack first = es.submit(new RequestForm("n01", "deliverMedicine", "p02", "nursesRoom", "femaleWard")).join();
            assertTrue(first.accepted(), first.message());
            Ack second = es.submit(new RequestForm("p02", "provideInfo", "p03", "femaleWard", "maleWard")).join();
            assertTrue(second.accepted(), second.message());
            Ack looping = es.submit(new RequestForm("n02", "guidePatient", "p03", "nursesRoom", "vipCabin")).join();
            assertFalse(looping.accepted());
            assertTrue(looping.message().contains("time limit of 300 ms"), looping.message());
            assertEquals(List.of(first.requestId(), second.requestId()), es.currentPlan().order());
            assertEquals(SupervisorState.IN_SERVICE, es.state(), "the robot stays in service");
        } finally {
            es.shutdown();
        }
    }
}
