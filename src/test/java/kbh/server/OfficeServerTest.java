package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The office's access levels through the server (access_policy.P): only the
 * secretary asks for deliveries; a confidential object's category is shown
 * to nobody but the secretary and its receiver, not even the manager; staff
 * see only what is for them.
 */
class OfficeServerTest {
    private static TestServer server;
    private static String manager;
    private static String secretary;
    private static String kim;
    private static String lee;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-office-serve"), "--world", "office", "--speed", "20");
        manager = server.manager();
        secretary = server.addAndLogin(manager, "secretary", "secretary-secret");
        kim = server.addAndLogin(manager, "kim", "kim-secret-1");
        lee = server.addAndLogin(manager, "lee", "lee-secret-1");
    }

    @AfterAll
    static void stop() throws Exception {
        server.close();
    }

    private static String object(String category, String receiver, boolean confidential) {
        return "{\"service\":\"deliverObject\",\"for\":\"" + receiver + "\",\"item\":{\"category\":\"" + category
                + "\",\"confidential\":" + confidential + ",\"urgent\":false}}";
    }

    private static JsonNode find(TestServer.Reply list, long id) {
        for (JsonNode q : list.body()) {
            if (q.get("id").asLong() == id) {
                return q;
            }
        }
        return null;
    }

    @Test
    void aConfidentialObjectsCategoryIsForTheSecretaryAndItsReceiverOnly() throws Exception {
        TestServer.Reply r = server.post("/api/requests", secretary, object("Fax", "kim", true));
        assertEquals(201, r.status(), r.raw());
        long id = r.body().get("id").asLong();
        assertEquals("Fax", find(server.get("/api/requests", secretary), id).get("item").get("category").asText());
        assertEquals("Fax", find(server.get("/api/requests", kim), id).get("item").get("category").asText());
        JsonNode seenByManager = find(server.get("/api/requests", manager), id);
        assertEquals("confidential", seenByManager.get("item").get("category").asText(), seenByManager.toString());
        assertEquals(null, find(server.get("/api/requests", lee), id), "lee sees kim's object");
    }

    @Test
    void onlyTheSecretaryAsksForDeliveries() throws Exception {
        TestServer.Reply r = server.post("/api/requests", kim, object("Mail", "lee", false));
        assertEquals(403, r.status(), r.raw());
        assertEquals("requester_may_request", r.body().get("rule").asText());
        assertEquals(403, server.post("/api/robot/start", kim, null).status());
        TestServer.Reply unknown = server.post("/api/requests", secretary, object("Mail", "nobody", false));
        assertEquals(422, unknown.status(), unknown.raw());
    }

    @Test
    void theManagersPanelGetsNoEventOfAConfidentialObject() throws Exception {
        try (EventStreamClient desk = new EventStreamClient(server, secretary).awaitConnected();
                EventStreamClient managerPanel = new EventStreamClient(server, manager).awaitConnected()) {
            long id = server.post("/api/requests", secretary, object("Notes", "lee", true)).body().get("id").asLong();
            assertEquals(200, server.post("/api/robot/start", secretary, null).status());
            desk.await(e -> e.path("request").asLong() == id && e.get("kind").asText().equals("delivered"), 120_000);
            for (JsonNode e : managerPanel.drain(300)) {
                assertFalse(e.path("request").asLong() == id, "the manager saw the confidential object: " + e);
                assertFalse(e.get("text").asText().contains("Notes"), e.toString());
            }
            assertTrue(desk.seen().stream().anyMatch(e -> e.get("text").asText().contains("Notes")));
        }
    }

    @Test
    void theRemoteConsolesWhyOfAnObjectShowsTheLinesAboutItsReceiver() throws Exception {
        TestServer.Reply r = server.post("/api/requests", secretary, object("Mail", "lee", false));
        assertEquals(201, r.status(), r.raw());
        long id = r.body().get("id").asLong();
        java.util.List<String> expected = new java.util.ArrayList<>();
        for (JsonNode a : server.get("/api/why", secretary).body().path("about")) {
            if (a.path("request").asLong() == id) {
                a.path("lines").forEach(l -> expected.add(l.asText()));
            }
        }
        assertFalse(expected.isEmpty(), "the server names lines about the object");
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        kbh.cli.ConsoleCommand c = new kbh.cli.ConsoleCommand(new java.io.ByteArrayInputStream(
                ("login secretary\nsecretary-secret\nwhy " + id + "\nquit\n").getBytes(java.nio.charset.StandardCharsets.UTF_8)),
                new java.io.PrintStream(out, true, java.nio.charset.StandardCharsets.UTF_8));
        assertEquals(0, new picocli.CommandLine(c).execute("--connect", "http://127.0.0.1:" + server.port));
        String said = out.toString(java.nio.charset.StandardCharsets.UTF_8);
        for (String line : expected) {
            assertTrue(said.contains("  " + line), "why " + id + " on the remote console misses: " + line + "\n" + said);
        }
        assertFalse(said.contains("has no line about request " + id), said);
    }

    @Test
    void aCharacterPrologCannotCarryIsRefusedAtTheDoorWithASentence() throws Exception {
        // Before, the office answered a 503 with a NullPointerException's text for an emoji receiver.
        for (String body : List.of(object("Mail", "\uD83D\uDE00", false), object("Ma\uD83D\uDE00il", "kim", false))) {
            TestServer.Reply r = server.post("/api/requests", secretary, body);
            assertEquals(400, r.status(), r.raw());
            String error = r.body().get("error").asText();
            assertTrue(error.startsWith("the field '") && error.contains("a character beyond U+FFFF"), error);
            assertFalse(r.raw().contains("Exception"), r.raw());
        }
    }
}
