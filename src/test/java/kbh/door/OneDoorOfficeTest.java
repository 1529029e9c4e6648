package kbh.door;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import kbh.hri.ConsoleRun;
import kbh.planner.KBPlanner;
import kbh.scenario.ScenarioResult;
import kbh.scenario.ScenarioRunner;
import kbh.scenario.ScenarioScript;
import kbh.server.TestServer;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The office's questions at the one door, through a scenario script, the console, the HTTP API and the remote
 * console: an object of a category the Task-Procedure Base does not list, a member of staff asking for a delivery,
 * and a member of staff starting the robot. Each front-end shows the office Policy-Base's one sentence.
 */
class OneDoorOfficeTest {
    private static final Path WORLD = KbhHome.worlds().resolve("office.world");

    static final String UNKNOWN_CATEGORY = "unknown category 'Mial': the desk takes Mail, Fax, Notes, Report, Parcel,"
            + " CD (object_category/1 of the Task-Procedure Base)";
    static final String STAFF_REQUESTS = "kim may not request deliverObject for ali: only the secretary may ask for"
            + " deliveries (rule access_policy:requester_may_request)";
    static final String STAFF_STARTS = "kim may not start: only the secretary's desk (the secretary, the manager, the"
            + " operator) may start the robot (rule access_policy:no_rule_allows)";

    private static void assertAnswered(String shown, boolean staffRequests) {
        List<String> answers = staffRequests ? List.of(UNKNOWN_CATEGORY, STAFF_REQUESTS, STAFF_STARTS)
                : List.of(UNKNOWN_CATEGORY, STAFF_STARTS);
        for (String answer : answers) {
            assertTrue(shown.contains(answer), "missing the answer\n  " + answer + "\nin:\n" + shown);
        }
    }

    @Test
    void aScenarioScript(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("door.scenario");
        // A scenario's objects are the secretary's: the staff member acts only in 'start by kim'.
        Files.writeString(file, "scenario office\nworld " + WORLD + "\n"
                + "at 1 start by kim\n"
                + "at 2 object 1 Mial kim 0 0\n"
                + "at 3 start\n");
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file),
                new KBPlanner(KbhHome.policyBase("office"), KBPlanner.DEFAULT_TIME_LIMIT), WORLD);
        String timeline = String.join("\n", r.events().stream().map(e -> e.text()).toList());
        assertAnswered(timeline, false);
        assertTrue(timeline.contains("Start refused (" + file + ":3): " + STAFF_STARTS), timeline);
        assertTrue(r.refused());
    }

    @Test
    void theConsole() {
        String out = ConsoleRun.run("login secretary\nrequest Mial kim\nrequest mail kim\nlogin kim\n"
                + "request Mail ali\n"
                + "start\nquit\nquit\n", "--world", "office").output;
        assertAnswered(out, true);
        // A category typed in another case is the catalogue's own: accepted as Mail.
        assertTrue(out.contains("request 1 accepted: Mail for kim"), out);
    }

    @Test
    void theHttpApi(@TempDir Path data) throws Exception {
        try (TestServer server = new TestServer(data, "--speed", "20", "--world", "office")) {
            String manager = server.manager();
            String secretary = server.addAndLogin(manager, "secretary", "desk-secret-1");
            String kim = server.addAndLogin(manager, "kim", "staff-secret-1");
            List<String> shown = new ArrayList<>();
            shown.add(DoorQuestions.refused(object(server, secretary, "Mial", "kim"), 422));
            shown.add(DoorQuestions.refused(object(server, kim, "Mail", "ali"), 403));
            shown.add(DoorQuestions.refused(server.post("/api/robot/start", kim, null), 403));
            assertAnswered(String.join("\n", shown), true);
            // The web form's categories are the Task-Procedure Base's, in the form the setting contract lays out.
            TestServer.Reply form = server.get("/api/form", secretary);
            assertEquals("request CATEGORY RECEIVER [confidential] [urgent] [regular]", form.body().get("usage").asText());
            assertEquals("[\"Mail\",\"Fax\",\"Notes\",\"Report\",\"Parcel\",\"CD\"]",
                    form.body().get("fields").get(0).get("choices").toString(), form.raw());
            assertEquals("deliverObject", form.body().get("fixed").get("service").asText(), form.raw());
        }
    }

    @Test
    void theRemoteConsole(@TempDir Path data) throws Exception {
        try (TestServer server = new TestServer(data, "--speed", "20", "--world", "office")) {
            String manager = server.manager();
            server.addAndLogin(manager, "secretary", "desk-secret-1");
            server.addAndLogin(manager, "kim", "staff-secret-1");
            String out = ConsoleRun.run("login secretary\ndesk-secret-1\nrequest Mial kim\nlogin kim\n"
                    + "staff-secret-1\n"
                    + "request Mail ali\nstart\nquit\nquit\n", "--connect", "http://127.0.0.1:" + server.port).output;
            assertAnswered(out, true);
        }
    }

    private static TestServer.Reply object(TestServer server, String token, String category, String forWhom)
            throws Exception {
        var body = TestServer.JSON.createObjectNode().put("service", "deliverObject").put("for", forWhom);
        body.putObject("item").put("category", category).put("confidential", false).put("urgent", false);
        return server.post("/api/requests", token, body.toString());
    }


}
