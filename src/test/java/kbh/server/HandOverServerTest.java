package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * POST /api/requests/{id}/received on a server run with {@code --handovers confirmed}: the robot waits at the
 * hand-over until a person who may see the request confirms it.
 */
class HandOverServerTest {
    @Test
    void theNurseConfirmsTheHandOverOverTheNetwork() throws Exception {
        Path data = Files.createTempDirectory("kbh-handover-test");
        try (TestServer server = new TestServer(data, "--speed", "20", "--handovers", "confirmed")) {
            String manager = server.manager();
            String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
            String doctor = server.addAndLogin(manager, "p04", "patient-secret-4");
            TestServer.Reply r = server.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\",\"for\":\"p02\","
                    + "\"from\":\"nursesRoom\",\"to\":\"femaleWard\"}");
            assertEquals(201, r.status(), r.raw());
            long id = r.body().get("id").asLong();
            String path = "/api/requests/" + id + "/received";
            TestServer.Reply early = server.post(path, nurse, null);
            assertEquals(409, early.status(), early.raw());
            assertTrue(early.body().get("error").asText().contains("the robot is not waiting at a hand-over of request "
                    + id), early.raw());
            assertEquals(404, server.post(path, doctor, null).status(), "p04 may not see the nurse's request for p02");
            assertEquals(200, server.post("/api/robot/start", nurse, null).status());
            // The robot reaches the Nurses Room about 10 simulated seconds after the start (0.5 s at --speed 20) and
            // waits there 60 simulated seconds (3 s): within that time the confirmation is taken.
            long deadline = System.nanoTime() + 20_000_000_000L;
            TestServer.Reply confirmed;
            do {
                Thread.sleep(100);
                confirmed = server.post(path, nurse, null);
            } while (confirmed.status() == 409 && System.nanoTime() < deadline);
            assertEquals(200, confirmed.status(), confirmed.raw());
            assertEquals(id, confirmed.body().get("id").asLong());
            assertEquals(409, server.post(path, nurse, null).status(), "a hand-over is confirmed once");
        }
    }
}
