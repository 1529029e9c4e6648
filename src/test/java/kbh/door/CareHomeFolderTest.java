package kbh.door;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import kbh.cli.CliRunner;
import kbh.hri.ConsoleRun;
import kbh.planner.SettingFolder;
import kbh.server.TestServer;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A setting is a folder: the care home (src/main/prolog/carehome/, worlds/carehome.world and its scenario) runs
 * through kbh plan, kbh scenario, the console, kbh serve's HTTP API and the remote console, and KBH's own Java
 * names no setting that is not the thesis's (the web panel's part is {@code kbh.web.CareHomeWebPanelTest}).
 */
class CareHomeFolderTest {
    private static final String SETTING = "carehome";

    @Test
    void theFolderDeclaresItselfAndKbhFindsIt() {
        SettingFolder f = SettingFolder.bundled(SETTING);
        assertEquals(SETTING, f.name());
        assertEquals("the care home", f.title());
        assertEquals(SettingFolder.Contract.REQUESTS, f.contract());
        assertTrue(Files.isRegularFile(f.worldFile()), f.worldFile().toString());
        assertTrue(SettingFolder.bundledNames().contains(SETTING), SettingFolder.bundledNames().toString());
    }

    @Test
    void noJavaSourceOfKbhNamesASettingOtherThanTheThesisTwo() throws IOException {
        List<String> named = new ArrayList<>();
        List<String> words = new ArrayList<>();
        for (String name : SettingFolder.bundledNames()) {
            if (!name.equals("hospital") && !name.equals("office")) {
                SettingFolder f = SettingFolder.bundled(name);
                words.add(name.toLowerCase(Locale.ROOT));
                words.add(f.title().replaceFirst("^the ", "").toLowerCase(Locale.ROOT));
                words.add(f.world().toLowerCase(Locale.ROOT));
            }
        }
        assertTrue(words.contains(SETTING), "the care home is a bundled setting");
        try (Stream<Path> files = Files.walk(KbhHome.get().resolve("src/main/java"))) {
            for (Path p : files.filter(x -> x.toString().endsWith(".java")).toList()) {
                String text = Files.readString(p).toLowerCase(Locale.ROOT);
                for (String w : words) {
                    if (text.contains(w)) {
                        named.add(p.getFileName() + " names '" + w + "'");
                    }
                }
            }
        }
        assertEquals(List.of(), named);
    }

    @Test
    void kbhPlan() {
        CliRunner out = CliRunner.run("plan", SETTING);
        assertEquals(0, out.code(), out.err());
        // Care level before arrival order: K. Sato (level 3), H. Dahl (level 2), I. Moreau (level 1).
        assertTrue(out.out().contains("Requests: [2,3,1]"), out.out());
    }

    @Test
    void kbhScenario() {
        CliRunner out = CliRunner.run("scenario", SETTING);
        assertEquals(0, out.code(), out.out() + out.err());
        String t = out.out();
        // E. Novak (care level 3, in) first; K. Sato (care level 3) is out at first and visited later, but her
        // medicine goes before I. Moreau's breakfast (care level 1) once she is back.
        int novak = t.indexOf("Execution of resident E. Novak's request 4");
        int escort = t.indexOf("Execution of carer J. Silva's request 3");
        int back = t.indexOf("Attendance: resident K. Sato (r04) is back");
        int medicine = t.indexOf("Execution of nurse M. Okafor's request 2");
        int breakfast = t.indexOf("Execution of carer T. Berg's request 1");
        assertTrue(novak > 0 && novak < escort && escort < back && back < medicine && medicine < breakfast, t);
        assertTrue(t.contains("At kitchen: collect the meal at kitchen"), t);
        assertTrue(t.contains("Robot back at its start point, in front of Nurses' Station"), t);
        assertEquals(CliRunner.run("scenario", SETTING).out(), t, "the same scenario gives the same timeline");
    }

    @Test
    void theConsole() {
        String out = ConsoleRun.run("login r01\nrequest meal r01 kitchen room1\n"
                + "request meal r02 kitchen room2\nstart\n"
                + "login c01\nrequest medicine r03 nursesStation room3\nrequest escort r02 room2 garden\nwhy\n"
                + "quit\nquit\n", "--world", SETTING).output;
        assertTrue(out.startsWith("Welcome to Knowledge-Based Human-Centered Robot (KBH) services at the care home"
                + " (carehome.world)."), out);
        assertTrue(out.contains("request 1 accepted: deliverMeal for r01 from kitchen to room1"), out);
        assertTrue(out.contains("r01 may not request deliverMeal for r02: a resident may request services only for"
                + " themselves (rule access_policy:residents_ask_for_themselves)"), out);
        assertTrue(out.contains("r01 may not start: only the staff (nurses, carers, the manager, the operator) may"
                + " start the robot (rule access_policy:no_rule_allows)"), out);
        assertTrue(out.contains("c01 may not request deliverMedicine for r03: only a nurse may request"
                + " deliverMedicine (rule access_policy:category_may_request)"), out);
        assertTrue(out.contains("request 2 accepted: escortResident for r02 from room2 to garden"), out);
        assertTrue(out.contains("E. Novak (Care Level 3) needs the most care of the residents waiting"), out);
    }

    @Test
    void theHttpApiAndTheRemoteConsole(@TempDir Path data) throws Exception {
        try (TestServer server = new TestServer(data, "--speed", "20", "--world", SETTING)) {
            TestServer.Reply health = server.get("/api/health", null);
            assertEquals(SETTING, health.body().get("setting").asText(), health.raw());
            assertEquals("requests", health.body().get("contract").asText());
            String manager = server.manager();
            String carer = server.addAndLogin(manager, "c02", "carer-secret-2");
            server.addAndLogin(manager, "r03", "resident-secret-3");
            TestServer.Reply meal = server.post("/api/requests", carer, "{\"service\":\"meal\",\"for\":\"r03\","
                    + "\"from\":\"kitchen\",\"to\":\"205\"}");
            assertEquals(201, meal.status(), meal.raw());
            assertEquals("deliverMeal", meal.body().get("service").asText(), "the console word, read at the door");
            assertEquals("room3", meal.body().get("to").asText(), "a room's id is its name");
            TestServer.Reply again = server.post("/api/requests", carer, "{\"service\":\"deliverMeal\",\"for\":"
                    + "\"r03\",\"from\":\"kitchen\",\"to\":\"room3\"}");
            assertEquals(422, again.status(), again.raw());
            assertTrue(again.raw().contains("asks for this already"), again.raw());
            TestServer.Reply services = server.get("/api/services", carer);
            assertEquals("meal", services.body().get(0).get("console_word").asText(), services.raw());
            String out = ConsoleRun.run("login r03\nresident-secret-3\nrequest meal\nhelp request\n"
                    + "request escort r03 room3 lounge\nrequest meal r02 kitchen room2\nstart\nquit\nquit\n",
                    "--connect", "http://127.0.0.1:" + server.port).output;
            // The form is the folder's (the hospital contract's form/1, inherited); the services are the resident's.
            assertTrue(out.contains("the request has no FOR: say request SERVICE FOR FROM TO, e.g. request meal r03 "),
                    out);
            assertTrue(out.contains("SERVICE: what the robot is to do, by its word or its name: meal (deliverMeal),"
                    + " escort (escortResident)\n"), out);
            assertTrue(out.contains("accepted: escortResident for r03"), out);
            assertTrue(out.contains("r03 may not request deliverMeal for r02: a resident may request services only"
                    + " for themselves"), out);
            assertTrue(out.contains("r03 may not start: only the staff"), out);
        }
    }
}
