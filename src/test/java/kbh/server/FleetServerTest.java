package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/**
 * {@code kbh serve} on a world of two robots (hospital-fleet.world): one server, one Policy-Base, the fleet policy
 * naming the robot of each request. The requests say which robot holds them; a robot braked on its own hands on
 * what another may take, and the journal follows the request to its new robot; a medicine no robot may carry waits,
 * journalled, until r1 is released; after a restart the outstanding requests go through the fleet again with their
 * ids.
 */
class FleetServerTest {
    private static final String WORLD = KbhHome.worlds().resolve("hospital-fleet.world").toString();
    private static final String MEDICINE = "{\"service\":\"deliverMedicine\",\"for\":\"p02\",\"from\":\"nursesRoom\","
            + "\"to\":\"femaleWard\"}";
    private static final String OTHER_MEDICINE = "{\"service\":\"deliverMedicine\",\"for\":\"p01\",\"from\":"
            + "\"nursesRoom\",\"to\":\"maleWard\"}";
    private static final String INFO = "{\"service\":\"provideInfo\",\"for\":\"p02\",\"from\":\"femaleWard\","
            + "\"to\":\"maleWard\"}";

    private static TestServer serve(Path data) throws InterruptedException {
        // --speed 1: nothing moves far while the test looks; no Start Service, so nothing is served under it.
        return new TestServer(data, "--world", WORLD, "--kind", "hospital", "--speed", "1");
    }

    @Test
    void theFleetNamesARobotABrakedRobotHandsOnAndARestartDecidesAgain() throws Exception {
        Path data = Files.createTempDirectory("kbh-fleet-serve");
        long medicine;
        long info;
        try (TestServer server = serve(data)) {
            assertTrue(server.output().contains("fleet of 2 robots (r1, r2)"), server.output());
            String manager = server.manager();
            String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");

            JsonNode robots = server.get("/api/robots", nurse).body();
            assertEquals(List.of("r1", "r2"), names(robots));

            TestServer.Reply m = server.post("/api/requests", nurse, MEDICINE);
            assertEquals(201, m.status(), m.raw());
            assertEquals("r1", m.body().get("robot").asText(), "only r1 has the locked drawer: " + m.raw());
            medicine = m.body().get("id").asLong();
            // The 201 says the fleet policy's sentence, as the fleet console says it beside "accepted by r1".
            assertTrue(m.body().path("reason").asText().startsWith("request " + medicine + " went to r1: r2 has no"
                    + " locked drawer"), m.raw());
            TestServer.Reply i = server.post("/api/requests", nurse, INFO);
            assertEquals(201, i.status(), i.raw());
            info = i.body().get("id").asLong();
            String infoRobot = i.body().get("robot").asText();
            assertEquals("r2", infoRobot, "r2 reaches the Female Ward first: " + i.raw());

            // why gives the fleet policy's words first, then the robot's own plan.
            JsonNode why = server.get("/api/why", nurse).body();
            JsonNode aboutMedicine = about(why, medicine);
            assertTrue(aboutMedicine.get(0).asText().startsWith("request " + medicine + " went to r1: r2 has no locked"
                    + " drawer"), why.toString());

            // The other robot braked alone: the information request goes to r1, the medicine stays.
            TestServer.Reply braked = server.post("/api/robots/r2/brake", nurse, null);
            assertEquals(200, braked.status(), braked.raw());
            assertEquals("r2: braked", braked.body().get("message").asText());
            assertEquals("BRAKED", stateOf(server.get("/api/robots", nurse).body(), "r2"));
            assertTrue(!stateOf(server.get("/api/robots", nurse).body(), "r1").equals("BRAKED"), "r1 is not braked"
                    + " with r2");
            JsonNode infoNow = awaitRequest(server, nurse, info, q -> "r1".equals(q.path("robot").asText(null)));
            assertEquals("accepted", infoNow.get("state").asText(), infoNow.toString());
            assertEquals("taken by r1 from r2", infoNow.get("reason").asText(), infoNow.toString());

            // With r1 braked too, a new medicine waits for a robot with a locked drawer, journalled. The same
            // medicine as one r1 holds is refused at once, with the words of r1's door, as a lone robot refuses it.
            assertEquals(200, server.post("/api/robots/r1/brake", nurse, null).status());
            // (The fleet applies a brake before it takes the next request: no wait is needed.)
            TestServer.Reply waits = server.post("/api/requests", nurse, OTHER_MEDICINE);
            assertEquals(201, waits.status(), waits.raw());
            long waiting = waits.body().get("id").asLong();
            assertTrue(waits.body().path("robot").isMissingNode(), "no robot may take it now: " + waits.raw());
            assertEquals(List.of(waiting + "|accepted|null"), JournalRows.column(data, "SELECT id || '|' || state || '|' ||"
                    + " COALESCE(robot, 'null') FROM requests WHERE id = " + waiting));
            TestServer.Reply twice = server.post("/api/requests", nurse, MEDICINE);
            assertEquals(422, twice.status(), twice.raw());
            assertTrue(twice.body().get("error").asText().startsWith("request " + medicine + ", still outstanding,"
                    + " asks for this already"), twice.raw());
            // A medicine for p03 waits too; p03 leaves the stored facts meanwhile, so that r1's door refuses it when
            // it is released: it fails with that reason, not left accepted by nobody.
            TestServer.Reply gone = server.post("/api/requests", nurse, MEDICINE.replace("p02", "p03"));
            assertEquals(201, gone.status(), gone.raw());
            long leaves = gone.body().get("id").asLong();
            assertEquals(204, server.delete("/api/facts/user_facts/user/p03", manager).status());
            // Released, r1 takes the one, and its door refuses the other.
            assertEquals(200, server.post("/api/robots/r1/release", nurse, null).status());
            JsonNode taken = awaitRequest(server, nurse, waiting, q -> "r1".equals(q.path("robot").asText(null)));
            assertEquals("taken by r1 (it waited for a robot)", taken.get("reason").asText(), taken.toString());
            JsonNode failed = awaitRequest(server, nurse, leaves, q -> q.get("state").asText().equals("failed"));
            assertTrue(failed.get("reason").asText().startsWith("r1 refused it when it was taken from the waiting"
                    + " list: "), failed.toString());

            assertEquals(404, server.post("/api/robots/r9/brake", nurse, null).status());
            TestServer.Reply all = server.post("/api/robot/brake", nurse, null);
            assertEquals("r1: braked; r2: the robot is already braked", all.body().get("message").asText(),
                    all.raw());
            assertEquals("BRAKED", all.body().get("state").asText());
        }
        // A restart: every outstanding request is decided again by the fleet, with its id; a new one takes the next.
        try (TestServer server = serve(data)) {
            String nurse = server.login("n01", "nurse-secret-1");
            long deadline = System.nanoTime() + 30_000_000_000L;
            while (server.get("/api/health", null).body().path("replaying").asInt(-1) != 0
                    && System.nanoTime() < deadline) {
                Thread.sleep(50); // the last run's requests are handed to the fleet one by one
            }
            assertEquals(0, server.get("/api/health", null).body().path("replaying").asInt(-1), "the replay ended");
            JsonNode list = server.get("/api/requests", nurse).body();
            while (!allHeld(list) && System.nanoTime() < deadline) {
                Thread.sleep(50);
                list = server.get("/api/requests", nurse).body();
            }
            assertTrue(allHeld(list), "every outstanding request is held by a robot again: " + list);
            assertEquals("r1", requestIn(list, medicine).get("robot").asText(), list.toString());
            TestServer.Reply next = server.post("/api/requests", nurse, INFO.replace("p02", "p03"));
            assertEquals(201, next.status(), next.raw());
            long last = 0;
            for (JsonNode q : list) {
                last = Math.max(last, q.get("id").asLong());
            }
            assertEquals(last + 1, next.body().get("id").asLong(), "ids go on after the last run's");
        }
    }

    /** console --connect on a fleet's server: which robot took a request, each robot in status, one robot braked. */
    @Test
    void theRemoteConsoleNamesTheRobots() throws Exception {
        try (TestServer server = serve(Files.createTempDirectory("kbh-fleet-remote"))) {
            server.addAndLogin(server.manager(), "n01", "nurse-secret-1");
            java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
            kbh.cli.ConsoleCommand c = new kbh.cli.ConsoleCommand(new java.io.ByteArrayInputStream(("login n01\n"
                    + "nurse-secret-1\nrequest medicine p02 nursesRoom femaleWard\nbrake r2\nbrake r9\nstatus\nquit\n")
                    .getBytes(java.nio.charset.StandardCharsets.UTF_8)), new java.io.PrintStream(out, true,
                    java.nio.charset.StandardCharsets.UTF_8));
            int code = new picocli.CommandLine(c).execute("--connect", "http://127.0.0.1:" + server.port);
            String said = out.toString(java.nio.charset.StandardCharsets.UTF_8);
            assertEquals(0, code, said);
            assertTrue(said.contains("request 1 accepted (r1): "), said);
            assertTrue(said.contains("r2: braked"), said);
            assertTrue(said.contains("there is no robot 'r9'; the robots are r1, r2"), said);
            assertTrue(said.matches("(?s).*\\n  r1: state [A-Z_]+; at \\(.*"), said);
            assertTrue(said.matches("(?s).*\\n  r2: state BRAKED; at \\(.*"), said);
            assertTrue(said.contains("request 1 (n01: deliverMedicine for p02, nursesRoom -> femaleWard): accepted,"
                    + " r1"), said);
        }
    }

    /** @return whether every request not failed is held by a robot */
    private static boolean allHeld(JsonNode list) {
        for (JsonNode q : list) {
            if (!q.path("robot").isTextual() && !q.get("state").asText().equals("failed")) {
                return false;
            }
        }
        return true;
    }

    private static List<String> names(JsonNode robots) {
        List<String> out = new ArrayList<>();
        robots.forEach(r -> out.add(r.get("name").asText()));
        return out;
    }

    private static String stateOf(JsonNode robots, String name) {
        for (JsonNode r : robots) {
            if (r.get("name").asText().equals(name)) {
                return r.get("state").asText();
            }
        }
        throw new AssertionError("no robot " + name + " in " + robots);
    }

    private static JsonNode about(JsonNode why, long id) {
        for (JsonNode a : why.get("about")) {
            if (a.get("request").asLong() == id) {
                return a.get("lines");
            }
        }
        throw new AssertionError("why says nothing about request " + id + ": " + why);
    }

    private static JsonNode requestIn(JsonNode list, long id) {
        for (JsonNode q : list) {
            if (q.get("id").asLong() == id) {
                return q;
            }
        }
        throw new AssertionError("no request " + id + " in " + list);
    }

    /** @return the request once it satisfies the condition; the fleet applies a brake at its next step */
    private static JsonNode awaitRequest(TestServer server, String token, long id, Predicate<JsonNode> done)
            throws Exception {
        long deadline = System.nanoTime() + 30_000_000_000L;
        JsonNode q;
        do {
            q = requestIn(server.get("/api/requests", token).body(), id);
            if (done.test(q)) {
                return q;
            }
            Thread.sleep(50);
        } while (System.nanoTime() < deadline);
        throw new AssertionError("request " + id + " did not get there: " + q);
    }

}
