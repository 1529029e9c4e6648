package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.dataformat.yaml.YAMLMapper;
import java.io.IOException;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;

/**
 * docs/openapi.yaml against the real server: the document lists exactly the
 * server's routes; every documented operation answers a caller without a token
 * (or with a bad one) as documented; every plain GET answers the manager, a
 * nurse and a patient with a documented status and a body of the documented
 * schema; the fixed contract of log-in and requests holds; every status the
 * server gave during this test is one the document lists for that operation,
 * and every status the document lists was seen. Bodies are checked for type,
 * enum, required and undeclared fields. {@code -Dkbh.openapi=FILE} checks the
 * server against another document instead.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class OpenApiContractTest {
    private static final List<String> METHODS = List.of("get", "post", "put", "delete", "patch");
    private static JsonNode doc;
    private static Path data;
    private static TestServer server;
    private static String manager;
    private static String nurse;
    private static String patient;
    /** Every status the server gave, by "METHOD /template". */
    private static final Map<String, Set<Integer>> SEEN = new TreeMap<>();
    /** Statuses this test cannot bring about, and the test that does (it fills a real disk). */
    private static final Map<String, Set<Integer>> SEEN_ELSEWHERE = Map.of(
            "GET /api/health", Set.of(503), // StoreUnderAttackTest.onAFullDiskNoRequestIsTakenTheBrakeWorksAndHealthSaysSo
            "POST /api/requests/{id}/cancel", Set.of(503)); // FleetOnPostgresqlTest.theFleetPolicyNamesTheRobot...

    @BeforeAll
    static void start() throws Exception {
        // kbh.openapi: another document to check the server against (e.g. to see this test catch a wrong one)
        Path file = Path.of(System.getProperty("kbh.openapi",
                Path.of(System.getProperty("kbh.home", "."), "docs", "openapi.yaml").toString()));
        doc = new YAMLMapper().readTree(file.toFile());
        data = Files.createTempDirectory("kbh-openapi-test");
        // Hand-overs wait for a confirmation, so that POST .../received can be seen to answer 200.
        server = new TestServer(data, "--speed", "20", "--handovers", "confirmed");
        manager = server.manager();
        record("POST", "/api/login", 200);
        nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
        patient = server.addAndLogin(manager, "p02", "patient-secret-2");
        record("POST", "/api/users", 201); // addAndLogin fails unless it got 201, then 200
    }

    @AfterAll
    static void stop() throws Exception {
        if (server != null) {
            server.close();
        }
        if (data != null) {
            try (Stream<Path> files = Files.walk(data)) {
                files.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }

    // ---- the document itself

    @Test
    @Order(1)
    void theDocumentListsExactlyTheServersRoutesEachWithItsResponses() {
        assertEquals("3.0.3", doc.path("openapi").asText());
        assertEquals("bearer", doc.at("/components/securitySchemes/bearerAuth/scheme").asText(),
                "no bearerAuth scheme");
        Set<String> documented = new TreeSet<>();
        List<String> wrong = new ArrayList<>();
        for (Op op : operations()) {
            documented.add(op.key());
            Set<Integer> codes = op.codes();
            if (codes.stream().noneMatch(c -> c >= 200 && c < 300)) {
                wrong.add(op.key() + " documents no success");
            }
            if (!op.isPublic() && !codes.contains(401)) {
                wrong.add(op.key() + " is protected but does not document 401");
            }
            for (int c : codes) {
                JsonNode schema = op.schema(c);
                if (c >= 400 && (schema == null
                        || !schema.path("$ref").asText().equals("#/components/schemas/ErrorView"))) {
                    wrong.add(op.key() + " " + c + " is not an ErrorView");
                }
            }
        }
        // The routes as the running server registered them, not a list kept here.
        Set<String> routes = new TreeSet<>(server.routes());
        assertTrue(routes.size() > 20, "the server reports too few routes: " + routes);
        assertEquals(routes, documented, "the document's operations are not the server's routes");
        List<String> refs = new ArrayList<>();
        collectRefs(doc, refs);
        for (String ref : refs) {
            if (!ref.startsWith("#/") || doc.at(ref.substring(1)).isMissingNode()) {
                wrong.add("unresolved $ref " + ref);
            }
        }
        assertFalse(refs.isEmpty());
        assertTrue(wrong.isEmpty(), String.join("\n", wrong));
    }

    @Test
    @Order(2)
    void aMethodThePathDoesNotDocumentIsNotAllowed() throws Exception {
        List<String> wrong = new ArrayList<>();
        for (Map.Entry<String, JsonNode> path : fields(doc.get("paths"))) {
            for (String m : METHODS) {
                if (!path.getValue().has(m)) {
                    // Accept: text/event-stream passes the check that /api/events makes of every method
                    TestServer.Reply r = send(m.toUpperCase(), concrete(path.getKey()), manager, "{}",
                            "text/event-stream");
                    // 405, not 404: the path is there, the method is not (issue 27)
                    if (r.status() != 405 || r.body() == null
                            || !r.body().path("error").asText().contains(" is not allowed on ")) {
                        wrong.add(m.toUpperCase() + " " + path.getKey() + " is not documented but gave " + r.status()
                                + " " + r.raw());
                    }
                }
            }
        }
        assertTrue(wrong.isEmpty(), String.join("\n", wrong));
    }

    // ---- (a) no token

    @Test
    @Order(3)
    void withoutATokenEveryOperationAnswersAsDocumented() throws Exception {
        List<String> wrong = new ArrayList<>();
        for (Op op : operations()) {
            String body = op.method().equals("POST") || op.method().equals("PUT") ? "{}" : null;
            TestServer.Reply r = call(op.method(), op.path(), concrete(op.path()), null, body);
            if (op.isPublic()) {
                if (r.status() == 401) {
                    wrong.add(op.key() + " is documented as needing no token but gave 401: " + r.raw());
                }
                if (!op.codes().contains(r.status())) {
                    wrong.add(op.key() + " without a token: " + r.status() + " is not documented " + op.codes());
                }
                if (op.path().equals("/api/health") && r.status() != 200) {
                    wrong.add("GET /api/health without a token gave " + r.status() + " " + r.raw());
                }
            } else {
                if (r.status() != 401) {
                    wrong.add(op.key() + " without a token gave " + r.status() + ", not 401: " + r.raw());
                }
                TestServer.Reply bad = call(op.method(), op.path(), concrete(op.path()), "not-a-token", body);
                if (bad.status() != 401) {
                    wrong.add(op.key() + " with a bad token gave " + bad.status() + ", not 401: " + bad.raw());
                }
            }
            wrong.addAll(conforms(op, r));
        }
        assertTrue(wrong.isEmpty(), String.join("\n", wrong));
    }

    // ---- (b) the plain GETs for each role

    @Test
    @Order(4)
    void everyPlainGetAnswersEachRoleWithADocumentedStatusAndBody() throws Exception {
        List<String> wrong = new ArrayList<>();
        Set<String> managersOnly = Set.of("/api/audit", "/api/users", "/api/facts");
        Set<String> staffOnly = Set.of("/api/plan", "/api/why");
        int checked = 0;
        for (Op op : operations()) {
            if (!op.method().equals("GET") || op.path().contains("{") || op.path().equals("/api/events")) {
                continue;
            }
            for (String who : List.of("manager", "nurse", "patient")) {
                String token = who.equals("manager") ? manager : who.equals("nurse") ? nurse : patient;
                TestServer.Reply r = call("GET", op.path(), op.path(), token, null);
                checked++;
                if (!op.codes().contains(r.status())) {
                    wrong.add(op.key() + " as " + who + ": " + r.status() + " is not documented " + op.codes() + " "
                            + r.raw());
                }
                boolean refused = !who.equals("manager") && (managersOnly.contains(op.path())
                        || who.equals("patient") && staffOnly.contains(op.path()));
                int expected = refused ? 403 : 200;
                if (r.status() != expected) {
                    wrong.add(op.key() + " as " + who + " gave " + r.status() + ", the access policy says " + expected
                            + ": " + r.raw());
                }
                wrong.addAll(conforms(op, r).stream().map(s -> who + ": " + s).toList());
            }
        }
        assertTrue(wrong.isEmpty(), String.join("\n", wrong));
        assertEquals(15 * 3, checked, "the plain GETs of the document");
    }

    // ---- (c) the fixed contract

    @Test
    @Order(5)
    void logInGivesTokenUserAndRoleAndAWrongSecretIs401() throws Exception {
        TestServer.Reply ok = call("POST", "/api/login", "/api/login", null,
                "{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}");
        assertEquals(200, ok.status(), ok.raw());
        for (String f : List.of("token", "user", "role")) {
            assertTrue(ok.body().hasNonNull(f) && !ok.body().get(f).asText().isBlank(), "no " + f + ": " + ok.raw());
        }
        assertEquals("n01", ok.body().get("user").asText());
        assertEquals("nurse", ok.body().get("role").asText());
        assertNoProblems(conforms(op("POST", "/api/login"), ok));
        TestServer.Reply me = call("GET", "/api/me", "/api/me", ok.body().get("token").asText(), null);
        assertEquals(200, me.status(), me.raw());
        assertEquals("n01", me.body().path("user").asText());

        TestServer.Reply wrong = call("POST", "/api/login", "/api/login", null,
                "{\"user\":\"n01\",\"secret\":\"not-the-secret\"}");
        assertEquals(401, wrong.status(), wrong.raw());
        assertNoProblems(conforms(op("POST", "/api/login"), wrong));
        TestServer.Reply nobody = call("POST", "/api/login", "/api/login", null,
                "{\"user\":\"nobody\",\"secret\":\"not-the-secret\"}");
        assertEquals(401, nobody.status(), nobody.raw());
        TestServer.Reply half = call("POST", "/api/login", "/api/login", null, "{\"user\":\"n01\"}");
        assertEquals(400, half.status(), half.raw());
        // a good log-in clears the failure count again
        assertEquals(200, call("POST", "/api/login", "/api/login", null,
                "{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}").status());
    }

    @Test
    @Order(6)
    void requestsAre201ForTheNurse403ForThePatient422WhenInvalid400WhenMalformed401WithoutToken()
            throws Exception {
        Op post = op("POST", "/api/requests");
        int before = call("GET", "/api/requests", "/api/requests", nurse, null).body().size();

        TestServer.Reply ok = submit(nurse, hospital("deliverMedicine", "p04", "nursesRoom", "maleWard"));
        assertEquals(201, ok.status(), ok.raw());
        assertTrue(ok.body().path("id").asLong() > 0, ok.raw());
        assertEquals("accepted", ok.body().path("state").asText(), ok.raw());
        assertEquals("n01", ok.body().path("requested_by").asText(), ok.raw());
        assertEquals("p04", ok.body().path("requested_for").asText(), ok.raw());
        assertNoProblems(conforms(post, ok));
        long id = ok.body().get("id").asLong();

        TestServer.Reply refused = submit(patient, hospital("deliverMedicine", "p02", "nursesRoom", "femaleWard"));
        assertEquals(403, refused.status(), refused.raw());
        assertTrue(refused.body().hasNonNull("error"), refused.raw());
        String rule = refused.body().path("rule").asText();
        assertEquals("category_may_request", rule, refused.raw());
        assertTrue(refused.body().get("error").asText().contains(rule), "the error does not name the rule: "
                + refused.raw());
        assertNoProblems(conforms(post, refused));

        TestServer.Reply invalid = submit(nurse, hospital("deliverMedicine", "p02", "nursesRoom", "femalWard"));
        assertEquals(422, invalid.status(), invalid.raw());
        assertTrue(invalid.body().hasNonNull("error"), invalid.raw());
        assertNoProblems(conforms(post, invalid));

        List<String> wrong = new ArrayList<>();
        for (String malformed : List.of("{\"service\":\"deliverMedicine\",", "[1,2]", "", "null",
                "{\"service\":\"provideInfo\",\"for\":\"p02\",\"from\":\"femaleWard\",\"to\":\"maleWard\","
                        + "\"colour\":\"red\"}",
                "{\"service\":\"provideInfo\",\"from\":\"femaleWard\",\"to\":\"maleWard\"}",
                "{\"for\":\"p02\",\"from\":\"femaleWard\",\"to\":\"maleWard\"}",
                "{\"service\":1,\"for\":\"p02\"}",
                "{\"service\":\"provideInfo\",\"for\":\"p02\"} trailing")) {
            TestServer.Reply r = submit(nurse, malformed);
            if (r.status() != 400 || r.body() == null || !r.body().hasNonNull("error")) {
                wrong.add("body " + malformed + " gave " + r.status() + " " + r.raw() + ", not 400 with an error");
            }
        }
        assertTrue(wrong.isEmpty(), String.join("\n", wrong));

        // a hospital request names from and to: without them it is a missing field (400)
        TestServer.Reply noFrom = submit(nurse, "{\"service\":\"provideInfo\",\"for\":\"p02\"}");
        assertEquals(400, noFrom.status(), noFrom.raw());
        assertNoProblems(conforms(post, noFrom));

        TestServer.Reply big = submit(nurse, "{\"service\":\"" + "x".repeat(20_000) + "\"}");
        assertEquals(413, big.status(), big.raw());

        TestServer.Reply anonymous = call("POST", "/api/requests", "/api/requests", null,
                hospital("provideInfo", "p02", "femaleWard", "maleWard"));
        assertEquals(401, anonymous.status(), anonymous.raw());
        assertNoProblems(conforms(post, anonymous));

        // a patient past access_policy:max_outstanding(patient, N): 429 (distinct requests, or a duplicate is 422)
        String[] places = {"nursesRoom", "femaleWard", "maleWard", "receptionRoom", "intensiveCareUnit"};
        TestServer.Reply full = null;
        int quota = 0;
        for (int i = 0; i < 20 && (full == null || full.status() != 429); i++) {
            full = submit(patient, hospital("provideInfo", "p02", places[i % 5], places[(i + 1 + i / 5) % 5]));
            quota += full.status() == 201 ? 1 : 0;
        }
        assertEquals(429, full.status(), full.raw());
        assertEquals("max_outstanding", full.body().path("rule").asText(), full.raw());
        assertNoProblems(conforms(post, full));

        TestServer.Reply list = call("GET", "/api/requests", "/api/requests", nurse, null);
        assertEquals(200, list.status(), list.raw());
        assertEquals(before + 1 + quota, list.body().size(), "only the 201s made a request: " + list.raw());
        assertNoProblems(conforms(op("GET", "/api/requests"), list));
        JsonNode items = resolve(op("GET", "/api/requests").schema(200).get("items"));
        Set<String> states = new LinkedHashSet<>();
        items.at("/properties/state/enum").forEach(s -> states.add(s.asText()));
        assertEquals(Set.of("accepted", "scheduled", "in_service", "completed", "failed", "cancelled"), states);
        boolean found = false;
        for (JsonNode q : list.body()) {
            for (JsonNode f : items.get("required")) {
                assertTrue(q.has(f.asText()), "no " + f.asText() + " in " + q);
            }
            assertTrue(states.contains(q.path("state").asText()), "state not in " + states + ": " + q);
            found |= q.path("id").asLong() == id;
        }
        assertTrue(found, "request " + id + " is not listed: " + list.raw());
        for (JsonNode q : call("GET", "/api/requests", "/api/requests", patient, null).body()) {
            assertTrue(q.path("requested_by").asText().equals("p02") || q.path("requested_for").asText().equals("p02"),
                    "the patient sees another's request: " + q);
        }
    }

    // ---- more of the documented statuses, so that (d) sees them

    @Test
    @Order(7)
    void cancellingAnswersAsDocumented() throws Exception {
        Op cancel = op("POST", "/api/requests/{id}/cancel");
        TestServer.Reply r = submit(nurse, hospital("deliverMedicine", "p02", "nursesRoom", "femaleWard"));
        assertEquals(201, r.status(), r.raw());
        String path = "/api/requests/" + r.body().get("id").asLong() + "/cancel";
        TestServer.Reply no = call("POST", cancel.path(), path, patient, null);
        assertEquals(403, no.status(), no.raw());
        assertEquals("may_cancel/2", no.body().path("rule").asText(), no.raw());
        TestServer.Reply yes = call("POST", cancel.path(), path, nurse, null);
        assertEquals(200, yes.status(), yes.raw());
        assertEquals("cancelled", yes.body().path("state").asText(), yes.raw());
        TestServer.Reply again = call("POST", cancel.path(), path, nurse, null);
        assertEquals(409, again.status(), again.raw());
        assertEquals(400, call("POST", cancel.path(), "/api/requests/abc/cancel", nurse, null).status());
        assertEquals(400, call("POST", cancel.path(), "/api/requests/0/cancel", nurse, null).status());
        assertEquals(404, call("POST", cancel.path(), "/api/requests/99999/cancel", nurse, null).status());
        for (TestServer.Reply x : List.of(no, yes, again)) {
            assertNoProblems(conforms(cancel, x));
        }
    }

    @Test
    @Order(8)
    void robotCommandsAnswerAsDocumented() throws Exception {
        TestServer.Reply braked = command("brake", patient, 200);
        assertEquals("BRAKED", braked.body().path("state").asText(), braked.raw());
        assertTrue(braked.body().path("done").asBoolean(), braked.raw());
        assertEquals("no_rule_allows", command("release", patient, 403).body().path("rule").asText());
        command("release", nurse, 200);
        command("schedule", nurse, 200);
        command("reschedule", manager, 200);
        command("start", patient, 403);
        command("stop", patient, 403);
        command("schedule", patient, 403);
        command("reschedule", patient, 403);
        TestServer.Reply stopped = command("stop", nurse, 200);
        assertEquals("BRAKED", stopped.body().path("state").asText(), stopped.raw());
        TestServer.Reply twice = command("brake", nurse, 200);
        assertFalse(twice.body().path("done").asBoolean(), "braking a braked robot did something: " + twice.raw());
        command("release", nurse, 200);
        TestServer.Reply started = command("start", nurse, 200);
        assertTrue(started.body().path("done").asBoolean(), started.raw());
        TestServer.Reply robot = call("GET", "/api/robot", "/api/robot", patient, null);
        assertEquals(200, robot.status());
        assertNoProblems(conforms(op("GET", "/api/robot"), robot));
    }

    @Test
    @Order(9)
    void usersAndLogInsAnswerAsDocumented() throws Exception {
        String add = "/api/users";
        String login = "/api/login";
        assertEquals(409, users("POST", add, add, manager, creds("n01", "whatever-1")));
        assertEquals(400, users("POST", add, add, manager, creds("N01", "whatever-1")));
        assertEquals(400, users("POST", add, add, manager, creds("guest", "short")));
        assertEquals(403, users("POST", add, add, nurse, creds("guest", "whatever-1")));
        assertEquals(413, users("POST", add, add, manager, creds("guest", "x".repeat(20_000))));
        // an id the Policy-Base gives no role is no account anybody could log in to: 422
        assertEquals(422, users("POST", add, add, manager, creds("guest", "guest-secret")));
        // an account whose person leaves the stored facts: 403 at log-in; five wrong secrets lock it: 429
        assertEquals(201, users("POST", add, add, manager, creds("p05", "guest-secret")));
        TestServer.Reply gone = server.delete("/api/facts/user_facts/user/p05", manager);
        assertEquals(204, gone.status(), gone.raw());
        assertEquals(403, users("POST", login, login, null, creds("p05", "guest-secret")));
        for (int i = 0; i < 5; i++) {
            assertEquals(401, users("POST", login, login, null, creds("p05", "guess-" + i)));
        }
        assertEquals(429, users("POST", login, login, null, creds("p05", "guest-secret")));
        assertEquals(413, users("POST", login, login, null, creds("x".repeat(20_000), "guest-secret")));
        // a log-in not sent as JSON (a web page of another site may post text/plain without asking): 415
        TestServer.Reply plain = server.send(HttpRequest.newBuilder(server.uri(login))
                .header("Content-Type", "text/plain").POST(HttpRequest.BodyPublishers.ofString(creds("n01",
                        "nurse-secret-1"))).build());
        record("POST", login, plain.status());
        assertEquals(415, plain.status(), plain.raw());
        assertNoProblems(conforms(op("POST", login), plain));

        String secret = "/api/users/{id}/secret";
        assertEquals(403, users("PUT", secret, "/api/users/p05/secret", nurse, "{\"secret\":\"new-secret-1\"}"));
        assertEquals(404, users("PUT", secret, "/api/users/nobody/secret", manager, "{\"secret\":\"new-secret-1\"}"));
        assertEquals(400, users("PUT", secret, "/api/users/p05/secret", manager, "{\"secret\":\"short\"}"));
        assertEquals(400, users("PUT", secret, "/api/users/p05/secret", manager, "{\"password\":\"new-secret-1\"}"));
        assertEquals(413, users("PUT", secret, "/api/users/p05/secret", manager,
                "{\"secret\":\"" + "x".repeat(20_000) + "\"}"));
        assertEquals(204, users("PUT", secret, "/api/users/p05/secret", manager, "{\"secret\":\"new-secret-1\"}"));
        assertEquals(403, users("POST", login, login, null, creds("p05", "new-secret-1")),
                "a new secret lifts the lock (the account still has no role)");

        // one's own secret, without manage_users: the current one is asked (400 without, 403 when wrong); then 204,
        // and every session of the account ends, this one too
        assertEquals(400, users("PUT", secret, "/api/users/n01/secret", nurse, "{\"secret\":\"nurse-secret-2\"}"));
        assertEquals(403, users("PUT", secret, "/api/users/n01/secret", nurse,
                "{\"secret\":\"nurse-secret-2\",\"current\":\"not-the-secret\"}"));
        assertEquals(400, users("PUT", secret, "/api/users/n01/secret", nurse,
                "{\"secret\":\"password\",\"current\":\"nurse-secret-1\"}"), "a common secret was accepted");
        assertEquals(204, users("PUT", secret, "/api/users/n01/secret", nurse,
                "{\"secret\":\"nurse-secret-2\",\"current\":\"nurse-secret-1\"}"));
        assertEquals(401, call("GET", "/api/me", "/api/me", nurse, null).status());
        nurse = server.login("n01", "nurse-secret-2");
        record("POST", "/api/login", 200);

        String one = "/api/users/{id}";
        assertEquals(403, users("DELETE", one, "/api/users/p05", nurse, null));
        assertEquals(409, users("DELETE", one, "/api/users/manager", manager, null));
        assertEquals(404, users("DELETE", one, "/api/users/nobody", manager, null));
        assertEquals(204, users("DELETE", one, "/api/users/p05", manager, null));
        assertEquals(404, users("DELETE", one, "/api/users/p05", manager, null));

        assertEquals(400, call("GET", "/api/audit", "/api/audit?last=0", manager, null).status());
        TestServer.Reply audit = call("GET", "/api/audit", "/api/audit?last=10000", manager, null);
        assertEquals(200, audit.status());
        assertNoProblems(conforms(op("GET", "/api/audit"), audit));

        // log-out: 204, and the token stops working
        String token = server.login("p02", "patient-secret-2");
        record("POST", "/api/login", 200);
        assertEquals(204, call("POST", "/api/logout", "/api/logout", token, null).status());
        assertEquals(401, call("GET", "/api/me", "/api/me", token, null).status());
    }

    @Test
    @Order(12)
    void confirmingAHandOverAnswersAsDocumented() throws Exception {
        Op received = op("POST", "/api/requests/{id}/received");
        TestServer.Reply r = submit(nurse, hospital("deliverMedicine", "p02", "nursesRoom", "femaleWard"));
        assertEquals(201, r.status(), r.raw());
        assertEquals(400, call("POST", received.path(), "/api/requests/abc/received", nurse, null).status());
        assertEquals(404, call("POST", received.path(), "/api/requests/99999/received", nurse, null).status());
        command("start", nurse, 200);
        // The robot serves the requests of the tests before; it waits at each hand-over (60 or 120 simulated s, 3 or
        // 6 s at --speed 20) until confirmed: confirm whichever it waits at.
        List<TestServer.Reply> replies = new ArrayList<>();
        TestServer.Reply yes = null;
        long deadline = System.nanoTime() + 120_000_000_000L;
        while (yes == null && System.nanoTime() < deadline) {
            for (JsonNode q : send("GET", "/api/requests", nurse, null).body()) {
                TestServer.Reply x = call("POST", received.path(), "/api/requests/" + q.path("id").asLong()
                        + "/received", nurse, null);
                replies.add(x);
                if (x.status() == 200) {
                    yes = x;
                    break;
                }
                assertEquals(409, x.status(), x.raw());
            }
            Thread.sleep(100);
        }
        assertTrue(yes != null, "the robot never waited at a hand-over");
        assertTrue(replies.stream().anyMatch(x -> x.status() == 409), "no 409 was seen");
        for (TestServer.Reply x : replies.subList(Math.max(0, replies.size() - 3), replies.size())) {
            assertNoProblems(conforms(received, x));
        }
    }

    @Test
    @Order(13)
    void aRobotBrakedByItsNameAnswersAsDocumented() throws Exception {
        // A lone robot answers by its name in the world file (hospital.world's "kbh") as a fleet's robot does.
        for (String[] c : new String[][] {{"brake", "patient", "200"}, {"release", "patient", "403"},
                {"release", "nurse", "200"}}) {
            String template = "/api/robots/{name}/" + c[0];
            TestServer.Reply r = call("POST", template, "/api/robots/kbh/" + c[0], c[1].equals("nurse") ? nurse
                    : patient, null);
            assertEquals(Integer.parseInt(c[2]), r.status(), c[1] + " " + c[0] + ": " + r.raw());
            assertNoProblems(conforms(op("POST", template), r));
            if (r.status() == 200) {
                assertEquals("kbh: " + (c[0].equals("brake") ? "braked" : "released"), r.body().path("message")
                        .asText(), r.raw());
            }
        }
        for (String command : List.of("brake", "release")) {
            TestServer.Reply r = call("POST", "/api/robots/{name}/" + command, "/api/robots/nobody/" + command, nurse,
                    null);
            assertEquals(404, r.status(), r.raw());
            assertTrue(r.body().path("error").asText().contains("the robots are kbh"), r.raw());
        }
    }

    @Test
    @Order(11)
    void storedFactsAnswerAsDocumented() throws Exception {
        TestServer.Reply all = call("GET", "/api/facts", "/api/facts", manager, null);
        assertEquals(200, all.status(), all.raw());
        assertNoProblems(conforms(op("GET", "/api/facts"), all));
        assertTrue(all.body().path("user_facts:user/5").size() >= 5, all.raw());
        assertEquals(403, call("GET", "/api/facts", "/api/facts", nurse, null).status());
        String one = "/api/facts/{module}/{name}/{key}";
        String fact = TestServer.JSON.createObjectNode()
                .put("fact", "user(p09,'G. Roe',patient,'Regular Patient',maleWard)").toString();
        TestServer.Reply added = call("PUT", one, "/api/facts/user_facts/user/p09", manager, fact);
        assertEquals(201, added.status(), added.raw());
        assertNoProblems(conforms(op("PUT", one), added));
        assertEquals(200, call("PUT", one, "/api/facts/user_facts/user/p09", manager, fact).status());
        assertEquals(422, call("PUT", one, "/api/facts/user_facts/user/p08", manager, fact).status());
        assertEquals(422, call("PUT", one, "/api/facts/user_facts/user/p09", manager, "{\"fact\":\"user(p09\"}")
                .status());
        assertEquals(400, call("PUT", one, "/api/facts/user_facts/user/p09", manager, "{\"text\":\"x\"}").status());
        assertEquals(413, call("PUT", one, "/api/facts/user_facts/user/p09", manager,
                "{\"fact\":\"" + "x".repeat(20_000) + "\"}").status());
        assertEquals(404, call("PUT", one, "/api/facts/object_facts/object/1", manager, fact).status());
        assertEquals(403, call("PUT", one, "/api/facts/user_facts/user/p09", nurse, fact).status());
        assertEquals(403, call("DELETE", one, "/api/facts/user_facts/user/p09", nurse, null).status());
        assertEquals(204, call("DELETE", one, "/api/facts/user_facts/user/p09", manager, null).status());
        assertEquals(404, call("DELETE", one, "/api/facts/user_facts/user/p09", manager, null).status());
    }

    @Test
    @Order(10)
    void theEventStreamTakesTheTokenInTheQueryOrTheHeaderAndSendsDocumentedEvents() throws Exception {
        JsonNode event = doc.at("/components/schemas/Event");
        for (boolean header : List.of(false, true)) {
            HttpRequest.Builder b = HttpRequest.newBuilder(server.uri("/api/events?since=-1"
                    + (header ? "" : "&token=" + nurse))).header("Accept", "text/event-stream");
            if (header) {
                b.header("Authorization", "Bearer " + nurse);
            }
            List<String> lines = sse(b.build(), "/api/events");
            assertTrue(lines.contains(": connected as n01"), "no connected comment: " + lines);
            List<String> wrong = new ArrayList<>();
            int events = 0;
            for (String l : lines) {
                if (l.startsWith("data:")) {
                    events++;
                    conform(TestServer.JSON.readTree(l.substring(5).trim()), event, "event", wrong, true);
                }
            }
            assertTrue(events > 0, "since=-1 sent no past event: " + lines);
            assertTrue(lines.stream().anyMatch(l -> l.startsWith("id:")), "no event ids: " + lines);
            assertNoProblems(wrong);
        }
        // a token but no Accept: text/event-stream (ours sends none): 406, and no stream
        TestServer.Reply plain = call("GET", "/api/events", "/api/events?token=" + nurse, null, null);
        assertEquals(406, plain.status(), plain.raw());
        assertNoProblems(conforms(op("GET", "/api/events"), plain));
    }

    // ---- (d) every status seen is documented

    @Test
    @Order(100)
    void everyStatusTheServerGaveIsDocumentedForItsOperation() {
        assertFalse(SEEN.isEmpty(), "no call was recorded");
        List<String> undocumented = new ArrayList<>();
        synchronized (SEEN) {
            for (Map.Entry<String, Set<Integer>> e : SEEN.entrySet()) {
                String[] mp = e.getKey().split(" ", 2);
                Op op = op(mp[0], mp[1]);
                for (int status : e.getValue()) {
                    if (!op.codes().contains(status)) {
                        undocumented.add(e.getKey() + " -> " + status + " (documented: " + op.codes() + ")");
                    }
                }
            }
        }
        assertTrue(undocumented.isEmpty(), "statuses the server gave that docs/openapi.yaml does not list:\n"
                + String.join("\n", undocumented));
    }

    @Test
    @Order(101)
    void everyDocumentedStatusWasSeenDuringThisTest() {
        List<String> never = new ArrayList<>();
        synchronized (SEEN) {
            for (Op op : operations()) {
                Set<Integer> left = new TreeSet<>(op.codes());
                left.removeAll(SEEN.getOrDefault(op.key(), Set.of()));
                left.removeAll(SEEN_ELSEWHERE.getOrDefault(op.key(), Set.of()));
                if (!left.isEmpty()) {
                    never.add(op.key() + " never gave " + left);
                }
            }
        }
        assertTrue(never.isEmpty(), "documented statuses this test never saw (check them, or make a call that gives"
                + " them):\n" + String.join("\n", never));
    }

    // ---- calls

    private static TestServer.Reply call(String method, String template, String path, String token, String body)
            throws IOException, InterruptedException {
        TestServer.Reply r = send(method, path, token, body);
        record(method, template, r.status());
        return r;
    }

    private static TestServer.Reply send(String method, String path, String token, String body)
            throws IOException, InterruptedException {
        return send(method, path, token, body, null);
    }

    private static TestServer.Reply send(String method, String path, String token, String body, String accept)
            throws IOException, InterruptedException {
        HttpRequest.Builder b = HttpRequest.newBuilder(server.uri(path)).timeout(Duration.ofSeconds(30));
        if (accept != null) {
            b.header("Accept", accept);
        }
        if (token != null) {
            b.header("Authorization", "Bearer " + token);
        }
        if (body != null) {
            b.header("Content-Type", "application/json");
        }
        return server.send(b.method(method, body == null ? HttpRequest.BodyPublishers.noBody()
                : HttpRequest.BodyPublishers.ofString(body)).build());
    }

    private static void record(String method, String template, int status) {
        synchronized (SEEN) {
            SEEN.computeIfAbsent(method + " " + template, k -> new TreeSet<>()).add(status);
        }
    }

    private static TestServer.Reply submit(String token, String body) throws IOException, InterruptedException {
        return call("POST", "/api/requests", "/api/requests", token, body);
    }

    private static String creds(String user, String secret) {
        return TestServer.JSON.createObjectNode().put("user", user).put("secret", secret).toString();
    }

    private static String hospital(String service, String forWhom, String from, String to) {
        return TestServer.JSON.createObjectNode().put("service", service).put("for", forWhom).put("from", from)
                .put("to", to).toString();
    }

    private static TestServer.Reply command(String command, String token, int expected) throws Exception {
        String path = "/api/robot/" + command;
        TestServer.Reply r = call("POST", path, path, token, null);
        assertEquals(expected, r.status(), "POST " + path + ": " + r.raw());
        assertNoProblems(conforms(op("POST", path), r));
        if (expected == 200) {
            assertEquals(command, r.body().path("command").asText(), r.raw());
        }
        return r;
    }

    /** @return the status of a call, after checking that its body conforms */
    private static int users(String method, String template, String path, String token, String body)
            throws Exception {
        TestServer.Reply r = call(method, template, path, token, body);
        assertNoProblems(conforms(op(method, template), r));
        return r.status();
    }

    /** Reads an event stream until the server's "connected" comment, then hangs up; the lines read. */
    private static List<String> sse(HttpRequest request, String template) throws Exception {
        HttpClient client = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
        HttpResponse<Stream<String>> resp = client.sendAsync(request, HttpResponse.BodyHandlers.ofLines())
                .get(10, TimeUnit.SECONDS);
        record("GET", template, resp.statusCode());
        assertEquals(200, resp.statusCode());
        assertTrue(resp.headers().firstValue("Content-Type").orElse("").startsWith("text/event-stream"),
                "content type " + resp.headers().firstValue("Content-Type"));
        BlockingQueue<String> lines = new LinkedBlockingQueue<>();
        Stream<String> body = resp.body();
        CompletableFuture.runAsync(() -> {
            try {
                body.forEach(lines::add);
            } catch (RuntimeException e) {
                // the stream closed under the reader
            }
        });
        List<String> read = new ArrayList<>();
        long deadline = System.currentTimeMillis() + 10_000;
        try {
            while (System.currentTimeMillis() < deadline) {
                String l = lines.poll(deadline - System.currentTimeMillis(), TimeUnit.MILLISECONDS);
                if (l == null) {
                    break;
                }
                read.add(l);
                if (l.startsWith(": connected")) {
                    return read;
                }
            }
            fail("the event stream did not say it was connected within 10 s: " + read);
            return read;
        } finally {
            body.close();
        }
    }

    // ---- the document

    /** An operation of the document. */
    private record Op(String method, String path, JsonNode node) {
        String key() {
            return method + " " + path;
        }

        boolean isPublic() {
            JsonNode s = node.has("security") ? node.get("security") : doc.path("security");
            return s.isArray() && s.isEmpty();
        }

        Set<Integer> codes() {
            Set<Integer> out = new TreeSet<>();
            fields(node.get("responses")).forEach(e -> out.add(Integer.parseInt(e.getKey())));
            return out;
        }

        /** @return the JSON schema of a response, or null when it has no JSON body */
        JsonNode schema(int status) {
            JsonNode r = node.path("responses").path(String.valueOf(status));
            if (r.isMissingNode()) {
                return null;
            }
            JsonNode s = resolve(r).path("content").path("application/json").path("schema");
            return s.isMissingNode() ? null : s;
        }
    }

    private static List<Op> operations() {
        List<Op> out = new ArrayList<>();
        for (Map.Entry<String, JsonNode> p : fields(doc.get("paths"))) {
            for (String m : METHODS) {
                if (p.getValue().has(m)) {
                    out.add(new Op(m.toUpperCase(), p.getKey(), p.getValue().get(m)));
                }
            }
        }
        return out;
    }

    private static Op op(String method, String path) {
        JsonNode n = doc.path("paths").path(path).path(method.toLowerCase());
        assertFalse(n.isMissingNode(), method + " " + path + " is not in the document");
        return new Op(method, path, n);
    }

    private static String concrete(String template) {
        return template.replace("/api/users/{id}", "/api/users/n01").replace("{id}", "1")
                .replace("{module}/{name}/{key}", "user_facts/user/p01").replace("{name}", "kbh");
    }

    private static JsonNode resolve(JsonNode n) {
        while (n != null && n.has("$ref")) {
            String ref = n.get("$ref").asText();
            JsonNode to = doc.at(ref.substring(1));
            assertFalse(to.isMissingNode(), "unresolved $ref " + ref);
            n = to;
        }
        return n;
    }

    private static void collectRefs(JsonNode n, List<String> out) {
        if (n.has("$ref")) {
            out.add(n.get("$ref").asText());
        }
        n.forEach(c -> collectRefs(c, out));
    }

    private static List<Map.Entry<String, JsonNode>> fields(JsonNode n) {
        List<Map.Entry<String, JsonNode>> out = new ArrayList<>();
        n.fields().forEachRemaining(out::add);
        return out;
    }

    /** @return how the reply differs from what the document says of its status: nothing when it conforms */
    private static List<String> conforms(Op op, TestServer.Reply r) {
        List<String> out = new ArrayList<>();
        if (!op.codes().contains(r.status())) {
            return out; // (d) reports it
        }
        JsonNode schema = op.schema(r.status());
        String at = op.key() + " " + r.status();
        if (schema == null) {
            if (!r.raw().isEmpty()) {
                out.add(at + " has a body the document does not give: " + r.raw());
            }
        } else if (r.body() == null) {
            out.add(at + " has no JSON body: '" + r.raw() + "'");
        } else {
            conform(r.body(), schema, at, out, true);
        }
        return out;
    }

    /**
     * Checks a value against a schema of the document: type, enum, nullable, every required property, and (when
     * closed) no property the schema does not declare; arrays item by item.
     */
    private static void conform(JsonNode v, JsonNode schema, String at, List<String> out, boolean closed) {
        JsonNode s = resolve(schema);
        if (s.has("allOf")) {
            Set<String> declared = new TreeSet<>();
            for (JsonNode part : s.get("allOf")) {
                conform(v, part, at, out, false);
                resolve(part).path("properties").fieldNames().forEachRemaining(declared::add);
            }
            if (closed && v.isObject()) {
                undeclared(v, declared, at, out);
            }
            return;
        }
        if (v == null || v.isNull()) {
            if (!s.path("nullable").asBoolean(false)) {
                out.add(at + " is null");
            }
            return;
        }
        String type = s.path("type").asText("");
        boolean ok = switch (type) {
            case "object" -> v.isObject();
            case "array" -> v.isArray();
            case "string" -> v.isTextual();
            case "integer" -> v.isIntegralNumber();
            case "number" -> v.isNumber();
            case "boolean" -> v.isBoolean();
            default -> true;
        };
        if (!ok) {
            out.add(at + " is not " + type + ": " + v);
            return;
        }
        if (s.has("enum")) {
            boolean listed = false;
            for (JsonNode e : s.get("enum")) {
                listed |= e.equals(v);
            }
            if (!listed) {
                out.add(at + " = " + v + " is not one of " + s.get("enum"));
            }
        }
        if (v.isObject()) {
            for (JsonNode req : s.path("required")) {
                if (!v.has(req.asText())) {
                    out.add(at + " has no required '" + req.asText() + "': " + v);
                }
            }
            JsonNode props = s.path("properties");
            JsonNode others = s.path("additionalProperties");
            for (Iterator<Map.Entry<String, JsonNode>> it = v.fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> f = it.next();
                if (props.has(f.getKey())) {
                    conform(f.getValue(), props.get(f.getKey()), at + "." + f.getKey(), out, true);
                } else if (others.isObject()) { // a map: every value has the one schema
                    conform(f.getValue(), others, at + "." + f.getKey(), out, true);
                }
            }
            if (closed && !others.isObject()) {
                Set<String> declared = new TreeSet<>();
                props.fieldNames().forEachRemaining(declared::add);
                undeclared(v, declared, at, out);
            }
        }
        if (v.isArray() && s.has("items")) {
            for (int i = 0; i < v.size(); i++) {
                conform(v.get(i), s.get("items"), at + "[" + i + "]", out, true);
            }
        }
    }

    private static void undeclared(JsonNode v, Set<String> declared, String at, List<String> out) {
        v.fieldNames().forEachRemaining(f -> {
            if (!declared.contains(f)) {
                out.add(at + " has '" + f + "', which the document does not declare: " + v);
            }
        });
    }

    private static void assertNoProblems(List<String> problems) {
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }
}
