package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import kbh.memory.Experience;
import kbh.memory.LongTermMemory;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The Memory Manager on the thesis's hospital scenario, with a real memory file: the experiences match the
 * timeline, the next run's ETA comes from them, and forget --person leaves nothing of a person in any table.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class HospitalMemoryTest {
    @TempDir
    static Path dir;

    private static Path memory() {
        return dir.resolve("hospital-memory.sqlite");
    }

    @Test
    @Order(1)
    void theExperiencesOfTheHospitalScenarioMatchItsTimeline() throws Exception {
        CliRunner r = CliRunner.run("scenario", "hospital", "--json", "--memory", memory().toString());
        assertEquals(0, r.code(), r.err());
        List<JsonNode> events = new ArrayList<>();
        ObjectMapper json = new ObjectMapper();
        for (String line : r.out().split("\n")) {
            JsonNode n = json.readTree(line);
            if (n.has("kind")) {
                events.add(n);
            }
        }
        List<long[]> legEvents = new ArrayList<>(); // start ms, end ms, request
        for (int i = 0; i < events.size(); i++) {
            JsonNode e = events.get(i);
            if (e.get("kind").asText().equals("leg") && e.has("request")) {
                long request = e.get("request").asLong();
                long end = -1;
                for (int j = i + 1; j < events.size() && end < 0; j++) {
                    JsonNode f = events.get(j);
                    if (f.path("request").asLong() == request && List.of("task", "nav_failed").contains(f.get("kind").asText())) {
                        end = Math.round(f.get("t").asDouble() * 1000);
                    }
                }
                legEvents.add(new long[] {Math.round(e.get("t").asDouble() * 1000), end, request});
            }
        }
        List<long[]> remembered = new ArrayList<>();
        try (LongTermMemory ltm = LongTermMemory.open(memory())) {
            List<LongTermMemory.Stored> all = ltm.experiences();
            assertEquals(3, all.size(), "one experience per request");
            for (LongTermMemory.Stored s : all) {
                assertEquals("completed", s.experience().outcome());
                for (Experience.Leg l : s.experience().legs()) {
                    assertEquals("arrived", l.outcome());
                    assertTrue(l.drivenMetres() > 0 && l.plannedMetres() > 0, l.toString());
                    remembered.add(new long[] {l.simStartMs(), l.simEndMs(), s.experience().requestId()});
                }
            }
            // The hand-over policy's tasks (take, hand, meet), each with whom it changed hands: the nurse gives the
            // medicine, p02 takes it, p03 joins the robot to be guided; the information's tasks are none.
            assertEquals(List.of("n01", "p02", "p03"), all.stream().flatMap(s -> s.experience().handOvers().stream())
                    .sorted((a, b) -> Long.compare(a.simMs(), b.simMs())).map(h -> h.receiver()).toList(),
                    "the hand-overs");
        }
        remembered.sort((a, b) -> Long.compare(a[0], b[0]));
        assertEquals(6, legEvents.size(), "the timeline's legs");
        assertEquals(legEvents.size(), remembered.size(), "as many legs remembered as on the timeline");
        for (int i = 0; i < legEvents.size(); i++) {
            assertEquals(List.of(legEvents.get(i)[0], legEvents.get(i)[1], legEvents.get(i)[2]),
                    List.of(remembered.get(i)[0], remembered.get(i)[1], remembered.get(i)[2]), "leg " + (i + 1));
        }
    }

    @Test
    @Order(2)
    void afterOneRunTheNextRunsEtaComesFromExperience() {
        List<String> learned = consoleStatus("--memory", memory().toString());
        assertTrue(learned.stream().anyMatch(l -> l.startsWith("  ETA of request 1: ")
                && l.endsWith("(from experience: 2 legs driven before)")), String.join("\n", learned));
        List<String> fresh = consoleStatus();
        assertTrue(fresh.stream().anyMatch(l -> l.startsWith("  ETA of request 1: ")
                && l.endsWith("(straight-line estimate)")), String.join("\n", fresh));
    }

    /** @return what status printed after one medicine request, before the service starts */
    private static List<String> consoleStatus(String... memoryArgs) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        String script = String.join("\n", "login n01", "request medicine p02 nursesRoom femaleWard", "status", "quit");
        List<String> args = new ArrayList<>(List.of("--speed", "200"));
        args.addAll(List.of(memoryArgs));
        int code = new CommandLine(new ConsoleCommand(new ByteArrayInputStream(script.getBytes(StandardCharsets.UTF_8)),
                out)).execute(args.toArray(new String[0]));
        assertEquals(0, code, bytes.toString(StandardCharsets.UTF_8));
        List<String> lines = List.of(bytes.toString(StandardCharsets.UTF_8).split("\\R"));
        int from = lines.indexOf("kbh> status");
        assertTrue(from >= 0, String.join("\n", lines));
        return lines.subList(from, lines.size());
    }

    @Test
    @Order(3)
    void showAndExportSayWhatIsRemembered() throws Exception {
        CliRunner shown = CliRunner.run("memory", "show", memory().toString(), "--json");
        assertEquals(0, shown.code(), shown.err());
        JsonNode j = new ObjectMapper().readTree(shown.out());
        assertEquals(4, j.get("experiences").size(), "three of the scenario, one left outstanding by the console");
        assertTrue(j.get("leg_durations").size() >= 5, shown.out());
        CliRunner csv = CliRunner.run("memory", "export", memory().toString());
        assertEquals(0, csv.code(), csv.err());
        String[] rows = csv.out().split("\n");
        assertEquals("experience_id,shift,request_id,service,leg,from,to,planned_m,driven_m,sim_start_s,sim_end_s,outcome",
                rows[0]);
        assertEquals(1 + 6, rows.length, "a line per leg: the console session drove none");
        CliRunner bad = CliRunner.run("memory", "forget", memory().toString(), "--before", "yesterday");
        assertEquals(2, bad.code());
        assertTrue(bad.err().contains("--before must be a date as yyyy-mm-dd"), bad.err());
    }

    @Test
    @Order(4)
    void forgetPersonLeavesNothingAboutThePersonInAnyTable() throws Exception {
        assertTrue(mentions("p02") > 0, "p02 asked for and received services");
        CliRunner r = CliRunner.run("memory", "forget", memory().toString(), "--person", "p02");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("erased 3 experience(s) mentioning p02"), r.out());
        assertEquals(0, mentions("p02"));
        try (LongTermMemory ltm = LongTermMemory.open(memory())) {
            assertEquals(List.of("guidePatient"), ltm.experiences().stream().map(s -> s.experience().service()).toList(),
                    "the doctor's request for p03 stays");
        }
    }

    /** @return how many cells of every table of the database hold the text */
    private static int mentions(String text) throws Exception {
        int n = 0;
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + memory()); Statement s = c.createStatement()) {
            TreeSet<String> tables = new TreeSet<>();
            try (ResultSet rs = s.executeQuery("SELECT name FROM sqlite_master WHERE type = 'table'")) {
                while (rs.next()) {
                    tables.add(rs.getString(1));
                }
            }
            assertFalse(tables.isEmpty());
            for (String t : tables) {
                List<String> columns = new ArrayList<>();
                try (ResultSet rs = s.executeQuery("PRAGMA table_info(\"" + t + "\")")) {
                    while (rs.next()) {
                        columns.add(rs.getString("name"));
                    }
                }
                for (String col : columns) {
                    try (ResultSet rs = s.executeQuery("SELECT COUNT(*) FROM \"" + t + "\" WHERE CAST(\"" + col
                            + "\" AS TEXT) LIKE '%" + text + "%'")) {
                        n += rs.getInt(1);
                    }
                }
            }
        }
        return n;
    }
}
