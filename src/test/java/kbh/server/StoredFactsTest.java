package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * The user facts live in the data folder: imported from the Policy-Base at
 * the first start, edited through the API and in force at once (a new patient
 * may log in, be served, and is named to the staff), and still so after the
 * next start.
 */
class StoredFactsTest {
    private static final String FACT = "user(p06,'F. Kay',patient,'Regular Patient',femaleWard)";

    @Test
    void aPatientAddedThroughTheApiIsKnownAtOnceAndAfterTheNextStart() throws Exception {
        Path data = Files.createTempDirectory("kbh-facts");
        String secret;
        try (TestServer first = new TestServer(data, "--speed", "20")) {
            secret = first.managerSecret;
            String manager = first.manager();
            assertTrue(first.output().contains("user_facts:user/5: 7 facts imported from the Policy-Base folder"),
                    first.output());
            TestServer.Reply all = first.get("/api/facts", manager);
            assertEquals(7, all.body().get("user_facts:user/5").size(), all.raw());
            String body = TestServer.JSON.createObjectNode().put("fact", FACT).toString();
            TestServer.Reply put = first.put("/api/facts/user_facts/user/p06", manager, body);
            assertEquals(201, put.status(), put.raw());
            assertEquals("now", put.body().get("applies").asText());
            assertEquals(422, first.put("/api/facts/user_facts/user/p06", manager,
                    "{\"fact\":\"user(p06,'F. Kay'\"}").status());
            assertEquals(422, first.put("/api/facts/user_facts/user/p06", manager, "{\"fact\":\"room(8406)\"}").status());
            assertEquals(422, first.put("/api/facts/user_facts/user/p07", manager, body).status(), "key mismatch");
            assertEquals(422, first.put("/api/facts/user_facts/user/p06", manager, TestServer.JSON.createObjectNode()
                    .put("fact", FACT + ". halt.").toString()).status(), "a second clause after the fact");
            // A term nested thousands deep once killed the JVM through JPL: refused with the facts files' limits.
            String deep = "user(p06," + "f(".repeat(3000) + "x" + ")".repeat(3000) + ",patient,'R',femaleWard)";
            TestServer.Reply nested = first.put("/api/facts/user_facts/user/p06", manager,
                    TestServer.JSON.createObjectNode().put("fact", deep).toString());
            assertEquals(422, nested.status(), nested.raw());
            assertTrue(nested.body().get("error").asText().contains("nested more than 64 levels deep"), nested.raw());
            assertEquals(200, first.get("/api/health", null).status(), "the server died of a nested fact");
            assertEquals(404, first.put("/api/facts/object_facts/object/1", manager, body).status());
            String nurse = first.addAndLogin(manager, "n01", "nurse-secret-1");
            assertEquals(403, first.put("/api/facts/user_facts/user/p06", nurse, body).status());
            assertEquals(201, first.post("/api/users", manager, "{\"user\":\"p06\",\"secret\":\"patient-secret-6\"}")
                    .status());
            // At once: the Policy-Base of this run knows p06 (access_policy:role/2), and so does the setting.
            assertEquals(200, first.post("/api/login", null, "{\"user\":\"p06\",\"secret\":\"patient-secret-6\"}")
                    .status());
            assertTrue(first.get("/api/people", nurse).raw().contains("F. Kay"), "the setting did not re-read its people");
            assertEquals(201, first.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\",\"for\":\"p06\","
                    + "\"from\":\"nursesRoom\",\"to\":\"femaleWard\"}").status());
            // Removed again, and put back: a removal is in force at once too.
            assertEquals(204, first.delete("/api/facts/user_facts/user/p06", manager).status());
            assertEquals(403, first.post("/api/login", null, "{\"user\":\"p06\",\"secret\":\"patient-secret-6\"}")
                    .status());
            assertEquals(201, first.put("/api/facts/user_facts/user/p06", manager, body).status());
        }
        try (TestServer second = new TestServer(data, "--speed", "20")) {
            assertTrue(second.output().contains("user_facts:user/5: 8 facts from the data folder"), second.output());
            String patient = second.login("p06", "patient-secret-6");
            String nurse = second.login("n01", "nurse-secret-1");
            boolean named = false;
            for (JsonNode p : second.get("/api/people", nurse).body()) {
                named |= p.get("id").asText().equals("p06") && p.get("description").asText().contains("F. Kay");
            }
            assertTrue(named, "the staff do not see the new patient");
            TestServer.Reply r = second.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\",\"for\":\"p06\","
                    + "\"from\":\"drugStore\",\"to\":\"femaleWard\"}");
            assertEquals(201, r.status(), r.raw());
            assertEquals(200, second.get("/api/requests", patient).status());
            assertEquals(null, secret == null ? null : second.managerSecret, "a second start made another manager");
        }
    }
}
