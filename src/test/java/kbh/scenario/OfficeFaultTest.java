package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.util.KbhHome;
import kbh.planner.KBPlanner;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A plan the world cannot carry out (a room the map lacks) stops before the robot moves, with a message. */
class OfficeFaultTest {
    @Test
    void aRoomMissingFromTheWorldIsNamedAndTheRobotStaysAtTheDesk(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("office", dir);
        Path persons = kb.resolve("person_facts.P");
        Files.writeString(persons, Files.readString(persons).replace("200404,8406,", "200404,8412,"));
        // The Policy-Base knows room 8412 (else it refuses the plan itself); the world has no such room.
        Path rooms = kb.resolve("room_facts.P");
        Files.writeString(rooms, Files.readString(rooms) + "room(8412).\n");
        ScenarioScript script = ScenarioScript.read(KbhHome.worlds().resolve("scenarios/office-case2.scenario"));
        ScenarioResult r = ScenarioRunner.run(script, new KBPlanner(kb, KBPlanner.DEFAULT_TIME_LIMIT),
                KbhHome.worlds().resolve("office.world"));
        assertTrue(r.refused(), "the run reports a fault");
        assertTrue(String.join("\n", r.report()).contains("the plan needs place '8412'"), String.join("\n", r.report()));
        assertTrue(r.trajectory().stream().allMatch(p -> Math.hypot(p.x() + 3.3, p.y()) < 0.01), "the robot did not move");
    }
}
