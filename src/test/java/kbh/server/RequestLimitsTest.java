package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.http.HttpRequest;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;

/**
 * Issue 27, rows 13 and 15: a patient cannot fill the robot's queue (access_policy:max_outstanding/2), and a
 * retry with the same Idempotency-Key makes no second request, also after a restart.
 */
class RequestLimitsTest {
    private static final String[] PLACES = {"nursesRoom", "femaleWard", "maleWard", "receptionRoom",
        "intensiveCareUnit"};

    private static String info(String forWhom, int i) {
        return TestServer.JSON.createObjectNode().put("service", "provideInfo").put("for", forWhom)
                .put("from", PLACES[i % 5]).put("to", PLACES[(i + 1 + i / 5) % 5]).toString();
    }

    private static TestServer.Reply post(TestServer server, String token, String key, String body) throws Exception {
        HttpRequest.Builder b = HttpRequest.newBuilder(server.uri("/api/requests"))
                .header("Authorization", "Bearer " + token).header("Content-Type", "application/json")
                .POST(HttpRequest.BodyPublishers.ofString(body));
        return server.send((key == null ? b : b.header("Idempotency-Key", key)).build());
    }

    @Test
    void aPatientMayHaveFiveOutstandingAndTheStaffAreNotHeldUp() throws Exception {
        Path data = Files.createTempDirectory("kbh-quota-test");
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            String manager = server.manager();
            String patient = server.addAndLogin(manager, "p02", "patient-secret-2");
            String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
            ExecutorService clients = Executors.newFixedThreadPool(8);
            List<Future<TestServer.Reply>> posts = new ArrayList<>();
            try {
                for (int i = 0; i < 40; i++) { // a flood of distinct requests, eight at a time
                    String body = info(i % 2 == 0 ? "p02" : "p03", i);
                    posts.add(clients.submit(() -> post(server, patient, null, body)));
                }
                int accepted = 0;
                TestServer.Reply refusal = null;
                for (Future<TestServer.Reply> f : posts) {
                    TestServer.Reply r = f.get();
                    if (r.status() == 201) {
                        accepted++;
                    } else if (r.status() == 429) {
                        refusal = r;
                    }
                }
                assertEquals(5, accepted, "max_outstanding(patient, 5)");
                assertTrue(refusal != null, "no 429");
                assertEquals("max_outstanding", refusal.body().get("rule").asText(), refusal.raw());
                assertEquals("p02 may not request more now: you have 5 requests waiting to be served, as many as you"
                        + " may have at once; cancel one or wait until one is done (rule access_policy:max_outstanding)",
                        refusal.body().get("error").asText());
                assertEquals(201, post(server, nurse, null, info("p04", 1)).status(), "the staff are not limited");
            } finally {
                clients.shutdownNow();
            }
        }
    }

    @Test
    void aRetryWithTheSameKeyGetsTheSameRequestAlsoAfterARestart() throws Exception {
        Path data = Files.createTempDirectory("kbh-idempotency-test");
        long id;
        String body = info("p04", 2);
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            String nurse = server.addAndLogin(server.manager(), "n01", "nurse-secret-1");
            // Eight retries of one post at once (a client that timed out and tried again): one request.
            ExecutorService clients = Executors.newFixedThreadPool(8);
            Set<Long> ids = new HashSet<>();
            try {
                List<Future<TestServer.Reply>> posts = new ArrayList<>();
                for (int i = 0; i < 8; i++) {
                    posts.add(clients.submit(() -> post(server, nurse, "order-7f3a", body)));
                }
                for (Future<TestServer.Reply> f : posts) {
                    TestServer.Reply r = f.get();
                    assertEquals(201, r.status(), r.raw());
                    ids.add(r.body().get("id").asLong());
                }
            } finally {
                clients.shutdownNow();
            }
            assertEquals(1, ids.size(), "one request for one key: " + ids);
            id = ids.iterator().next();
            TestServer.Reply other = post(server, nurse, "order-7f3a", info("p05", 3));
            assertEquals(422, other.status(), other.raw());
            assertEquals("the Idempotency-Key 'order-7f3a' came with another request (request " + id + "); a new"
                    + " request needs a new key", other.body().get("error").asText());
            assertEquals(400, post(server, nurse, "a key with spaces", body).status());
            assertEquals(201, post(server, nurse, null, info("p05", 4)).status(), "no key: a new request");
        }
        try (TestServer again = new TestServer(data, "--speed", "20")) {
            String nurse = again.login("n01", "nurse-secret-1");
            TestServer.Reply retry = post(again, nurse, "order-7f3a", body);
            assertEquals(201, retry.status(), retry.raw());
            assertEquals(id, retry.body().get("id").asLong(), "the key survives the restart");
            TestServer.Reply list = again.get("/api/requests", nurse);
            assertEquals(2, list.body().size(), "no request was made twice: " + list.raw());
        }
    }
}
