package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * kbh console on a world of two robots runs them as a fleet (issue 25): a request goes to the robot the fleet
 * policy names, status lists each robot, brake and release take a robot's name, a name of no robot is refused
 * with the fleet's names, and the robot left running serves on.
 */
class FleetConsoleTest {
    @Test
    void statusListsEachRobotAndTheBrakeActsOnTheOneNamed() {
        String script = String.join("\n", "login n01", "status", "request medicine p04 nursesRoom maleWard",
                "request guide p02 receptionRoom femaleWard", "start", "brake r2 checking its wheels", "status",
                "brake r9", "release r2", "why 42", "wait", "status", "quit", "quit");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new ConsoleCommand(new ByteArrayInputStream(script.getBytes(StandardCharsets.UTF_8)),
                out)).execute("--kind", "hospital", "--world", "worlds/hospital-fleet.world", "--speed", "200");
        String all = bytes.toString(StandardCharsets.UTF_8);
        assertEquals(0, code, all);
        List<String> lines = List.of(all.split("\\R"));
        assertTrue(lines.get(0).contains("a fleet of 2 robots, r1, r2"), all);

        List<String> first = after(lines, "kbh> status", 0);
        assertTrue(first.get(2).startsWith("  r1: state IN_SERVICE (service not started)"), all);
        assertTrue(first.get(3).startsWith("  r2: state IN_SERVICE (service not started)"), all);
        // Medicine needs r1's locked drawer: the fleet policy's words, said at the console that asked.
        assertTrue(lines.stream().anyMatch(l -> l.startsWith("request 1 accepted by r1 (request 1 went to r1: r2 has"
                + " no locked drawer")), all);
        assertTrue(lines.stream().anyMatch(l -> l.startsWith("request 2 accepted by r")), all);

        List<String> braked = after(lines, "kbh> status", 1);
        assertTrue(braked.stream().anyMatch(l -> l.startsWith("  r2: state BRAKED")), all);
        assertTrue(braked.stream().anyMatch(l -> l.startsWith("  r1: state IN_SERVICE;")), all);
        assertTrue(lines.stream().anyMatch(l -> l.contains("r2: Emergency brake: checking its wheels")), all);
        assertTrue(lines.contains("brake takes a robot of the fleet (r1, r2), or nothing for all of them; 'r9' is"
                + " none"), all);

        assertTrue(lines.contains("there is no request 42; status lists them"), all);
        List<String> end = after(lines, "kbh> status", 2);
        assertTrue(end.stream().anyMatch(l -> l.matches("  r1: request 1 .*: completed")), all);
        assertTrue(end.stream().anyMatch(l -> l.matches("  r\\d: request 2 .*: completed")), all);
    }

    @Test
    void aRequestNoRobotMayTakeWaitsIsListedAndCanBeWithdrawn() {
        // Every robot braked: the medicine needs r1's locked drawer, and no ready robot has one.
        List<String> lines = session("login n01", "brake", "request medicine p04 nursesRoom maleWard", "status", "why",
                "cancel 1", "status", "quit");
        String all = String.join("\n", lines);
        assertTrue(lines.stream().anyMatch(l -> l.startsWith("request 1 accepted; it waits for a robot that may take"
                + " it")), all);
        List<String> waiting = after(lines, "kbh> status", 0);
        assertTrue(waiting.stream().anyMatch(l -> l.startsWith("  request 1: waits for a robot")), all);
        assertTrue(lines.stream().anyMatch(l -> l.contains("Fleet: request 1 withdrawn by n01 while it waited")), all);
        List<String> after = after(lines, "kbh> status", 1);
        assertTrue(after.stream().noneMatch(l -> l.contains("request 1")), all);
        assertTrue(lines.stream().noneMatch(l -> l.contains("not served")), "quit asked about a withdrawn request: "
                + all);
    }

    private static List<String> session(String... commands) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new ConsoleCommand(new ByteArrayInputStream(String.join("\n", commands)
                .getBytes(StandardCharsets.UTF_8)), out)).execute("--kind", "hospital", "--world",
                "worlds/hospital-fleet.world", "--speed", "200");
        String all = bytes.toString(StandardCharsets.UTF_8);
        assertEquals(0, code, all);
        return List.of(all.split("\\R"));
    }

    /** @return the lines from the n-th (from 0) occurrence of a line on */
    private static List<String> after(List<String> lines, String line, int n) {
        int at = -1;
        for (int i = 0; i <= n; i++) {
            at = lines.subList(at + 1, lines.size()).indexOf(line) + at + 1;
        }
        return lines.subList(at, lines.size());
    }
}
