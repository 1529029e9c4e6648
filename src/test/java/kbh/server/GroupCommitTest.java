package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import kbh.server.store.Store;
import org.junit.jupiter.api.Test;

/**
 * Requests posted at once are written without waiting for the disk and made durable by group commits before their
 * 201s (issue 28): every request that got its 201 is in the data folder, accepted, with its audit line.
 */
class GroupCommitTest {
    private static final String[] PLACES = {"nursesRoom", "doctorsRoom", "drugStore", "receptionRoom",
        "intensiveCareUnit", "diagnosticLab", "femaleWard", "maleWard", "vipCabin"};

    @Test
    void everyRequestThatGotItsCreatedIsInTheStore() throws Exception {
        Path data = Files.createTempDirectory("kbh-group-commit");
        List<Long> created = new ArrayList<>();
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            String manager = server.manager();
            String[] tokens = {server.addAndLogin(manager, "n01", "nurse-secret-1"),
                server.addAndLogin(manager, "d01", "doctor-secret-1")};
            ExecutorService clients = Executors.newFixedThreadPool(8);
            List<Future<TestServer.Reply>> replies = new ArrayList<>();
            for (int i = 0; i < 48; i++) {
                String body = TestServer.JSON.createObjectNode().put("service", "deliverMedicine")
                        .put("for", "p0" + (1 + i % 5)).put("from", PLACES[i % PLACES.length])
                        .put("to", PLACES[(i / PLACES.length + 1 + i) % PLACES.length]).toString();
                String token = tokens[i % 2];
                replies.add(clients.submit(() -> server.post("/api/requests", token, body)));
            }
            for (Future<TestServer.Reply> f : replies) {
                TestServer.Reply r = f.get();
                if (r.status() == 201) {
                    created.add(r.body().get("id").asLong());
                } else {
                    assertEquals(422, r.status(), r.raw()); // the Policy-Base's own refusal (same place twice)
                }
            }
            clients.shutdown();
        }
        assertTrue(created.size() >= 30, created.size() + " requests created");
        try (Store store = Store.open(data)) {
            for (long id : created) {
                Store.RequestRow row = store.request(id);
                assertTrue(row != null && row.state().equals("accepted"), "request " + id + ": " + row);
            }
            long audited = store.audit(10_000).stream().filter(a -> a.action().equals("request")
                    && a.outcome().equals("allowed")).count();
            assertEquals(created.size(), audited, "an audit line for each request created");
        }
    }
}
