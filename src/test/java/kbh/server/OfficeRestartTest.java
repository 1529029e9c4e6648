package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * An office request accepted before a restart is taken again after it: it is replayed as it was posted (an
 * object for a receiver; the setting fills in from and to), not refused as a form with from and to.
 */
class OfficeRestartTest {
    @Test
    void anOutstandingObjectIsPlannedAgainAfterARestart(@TempDir Path data) throws Exception {
        long id;
        String secret = "desk-secret-1";
        try (TestServer first = new TestServer(data, "--speed", "20", "--world", "office")) {
            String desk = first.addAndLogin(first.manager(), "secretary", secret);
            TestServer.Reply r = first.post("/api/requests", desk, "{\"service\":\"deliverObject\",\"for\":\"kim\","
                    + "\"item\":{\"category\":\"mail\",\"confidential\":false,\"urgent\":false}}");
            assertEquals(201, r.status(), r.raw());
            id = r.body().get("id").asLong();
        }
        try (TestServer second = new TestServer(data, "--speed", "20", "--world", "office")) {
            String desk = second.login("secretary", secret);
            JsonNode mine = null;
            for (JsonNode q : second.get("/api/requests", desk).body()) {
                if (q.get("id").asLong() == id) {
                    mine = q;
                }
            }
            assertTrue(mine != null, "request " + id + " is gone after the restart");
            assertTrue(!mine.get("state").asText().equals("failed"), mine.toString());
            assertEquals("Mail", mine.get("item").get("category").asText(), mine.toString());
        }
    }
}
