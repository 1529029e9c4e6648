package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.util.ArrayList;
import java.util.List;
import kbh.cli.ServeCommand;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * The real server on a loopback port with a real SQLite file, driven by a
 * real HTTP client: the fixed contract, the access levels of
 * access_policy.P, bad input, two panels on the event stream, the journal.
 */
class ServerApiTest {
    private static Path data;
    private static TestServer server;
    private static String manager;
    private static String nurse;
    private static String doctor;
    private static String patient;

    @BeforeAll
    static void start() throws Exception {
        data = Files.createTempDirectory("kbh-serve-test");
        server = new TestServer(data, "--speed", "20");
        manager = server.manager();
        nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
        doctor = server.addAndLogin(manager, "d01", "doctor-secret-1");
        patient = server.addAndLogin(manager, "p02", "patient-secret-2");
    }

    @AfterAll
    static void stop() throws Exception {
        server.close();
    }

    private static String request(String service, String forWhom, String from, String to) {
        return TestServer.JSON.createObjectNode().put("service", service).put("for", forWhom).put("from", from)
                .put("to", to).toString();
    }

    private static TestServer.Reply submit(String token, String service, String forWhom, String from, String to)
            throws Exception {
        return server.post("/api/requests", token, request(service, forWhom, from, to));
    }

    @Test
    void logInGivesATokenWithTheRoleOfThePolicyBase() throws Exception {
        TestServer.Reply r = server.post("/api/login", null, "{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}");
        assertEquals(200, r.status());
        assertEquals("n01", r.body().get("user").asText());
        assertEquals("nurse", r.body().get("role").asText());
        assertTrue(r.body().get("token").asText().length() >= 40, r.raw());
        assertEquals(401, server.post("/api/login", null, "{\"user\":\"n01\",\"secret\":\"wrong-one\"}").status());
        assertEquals(401, server.post("/api/login", null, "{\"user\":\"nobody\",\"secret\":\"whatever1\"}").status());
        TestServer.Reply me = server.get("/api/me", r.body().get("token").asText());
        assertEquals("nurse", me.body().get("role").asText());
    }

    @Test
    void aNurseOrdersMedicineAndTheRequestIsOnDiskBeforeThe201() throws Exception {
        TestServer.Reply r = submit(nurse, "deliverMedicine", "p04", "nursesRoom", "maleWard");
        assertEquals(201, r.status(), r.raw());
        long id = r.body().get("id").asLong();
        assertEquals("accepted", r.body().get("state").asText());
        // Read the SQLite file itself, not the server's memory.
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"));
                ResultSet rs = c.createStatement().executeQuery("SELECT service, requested_by, requested_for, state"
                        + " FROM requests WHERE id = " + id)) {
            assertTrue(rs.next(), "request " + id + " is not in the journal");
            assertEquals("deliverMedicine", rs.getString(1));
            assertEquals("n01", rs.getString(2));
            assertEquals("p04", rs.getString(3));
        }
    }

    @Test
    void aPatientMayNotOrderMedicineAndTheRefusalNamesTheRule() throws Exception {
        TestServer.Reply r = submit(patient, "deliverMedicine", "p02", "nursesRoom", "femaleWard");
        assertEquals(403, r.status(), r.raw());
        assertEquals("category_may_request", r.body().get("rule").asText());
        assertTrue(r.body().get("error").asText().contains("only a doctor or nurse may request deliverMedicine"),
                r.raw());
        TestServer.Reply other = submit(patient, "guidePatient", "p03", "femaleWard", "maleWard");
        assertEquals(403, other.status());
        assertEquals("patients_ask_for_themselves", other.body().get("rule").asText());
        assertEquals(201, submit(patient, "provideInfo", "p02", "femaleWard", "maleWard").status());
    }

    @Test
    void thePlanAndTheRequestsGiveEachRequestAheadAnEta() throws Exception {
        TestServer.Reply r = submit(nurse, "deliverMedicine", "p02", "nursesRoom", "femaleWard");
        assertEquals(201, r.status(), r.raw());
        long id = r.body().get("id").asLong();
        JsonNode plan = server.get("/api/plan", nurse).body();
        JsonNode eta = null;
        for (JsonNode e : plan.get("etas")) {
            if (e.get("request").asLong() == id) {
                eta = e;
            }
        }
        assertTrue(eta != null, "the plan gives request " + id + " an ETA: " + plan);
        assertTrue(eta.get("t").asDouble() > 0 && eta.get("clock").asText().matches("\\d\\d:\\d\\d:\\d\\d"), plan.toString());
        assertTrue(eta.has("from_experience") && !eta.get("source").asText().isEmpty(), plan.toString());
        boolean listed = false;
        for (JsonNode q : server.get("/api/requests", nurse).body()) {
            if (q.get("id").asLong() == id) {
                // The robot's clock runs between the two calls; the estimate is the same plan's.
                listed = q.has("eta") && Math.abs(q.get("eta").get("t").asDouble() - eta.get("t").asDouble()) < 60;
            }
        }
        assertTrue(listed, "GET /api/requests gives the request its ETA too");
    }

    @Test
    void aPatientSeesOnlyTheirOwnRequestsAndNoPlan() throws Exception {
        assertEquals(201, submit(nurse, "deliverMedicine", "p03", "nursesRoom", "vipCabin").status());
        assertEquals(201, submit(nurse, "deliverMedicine", "p02", "drugStore", "femaleWard").status());
        TestServer.Reply mine = server.get("/api/requests", patient);
        assertEquals(200, mine.status());
        assertTrue(mine.body().size() >= 1);
        for (JsonNode q : mine.body()) {
            assertTrue(q.get("requested_by").asText().equals("p02") || q.get("requested_for").asText().equals("p02"),
                    "p02 sees another patient's request: " + q);
        }
        TestServer.Reply all = server.get("/api/requests", nurse);
        assertTrue(all.body().size() > mine.body().size(), "the nurse sees every request");
        assertEquals(403, server.get("/api/plan", patient).status());
        assertEquals(403, server.get("/api/why", patient).status());
        for (JsonNode p : server.get("/api/people", patient).body()) {
            assertEquals("p02", p.get("id").asText(), "a patient's panel names no other patient");
        }
        assertTrue(server.get("/api/people", nurse).body().size() >= 7);
    }

    @Test
    void meSaysWhatTheAccessPolicyLetsEachUserDo() throws Exception {
        List<String> nurseMay = may(nurse);
        List<String> patientMay = may(patient);
        for (String c : List.of("request", "schedule", "start", "stop", "brake", "release", "see_plan")) {
            assertTrue(nurseMay.contains(c), "a nurse may " + c + ": " + nurseMay);
        }
        // access_policy:anyone_may_brake; the other commands and the plan are the ward staff's.
        assertEquals(List.of("request", "brake"), patientMay);
        assertFalse(nurseMay.contains("manage_users"), nurseMay.toString());
        assertTrue(may(manager).contains("manage_users") && !may(manager).contains("request"), may(manager).toString());
        // What "may" says is what the commands do: a patient's start is refused, as listed.
        assertEquals(403, server.post("/api/robot/start", patient, null).status());
    }

    private static List<String> may(String token) throws Exception {
        TestServer.Reply me = server.get("/api/me", token);
        assertEquals(200, me.status(), me.raw());
        List<String> out = new ArrayList<>();
        me.body().get("may").forEach(a -> out.add(a.asText()));
        return out;
    }

    /**
     * The heading the API gives stays in (-180, 180] while the robot turns round and round: the simulator's yaw
     * grows without bound (GET /api/robot once said -1334.557). The test drives until the heading, unwrapped
     * from the poses, has gone past a half turn, so that an unnormalised yaw would have left the range.
     */
    @Test
    void theHeadingIsInRangeWhileTheRobotTurns() throws Exception {
        long there = submit(nurse, "provideInfo", "p01", "receptionRoom", "supportRoom").body().get("id").asLong();
        long back = submit(nurse, "provideInfo", "p01", "supportRoom", "drugStore").body().get("id").asLong();
        List<Double> yaws = new ArrayList<>();
        try (EventStreamClient map = new EventStreamClient(server, nurse, true).awaitConnected()) {
            assertEquals(200, server.post("/api/robot/start", nurse, null).status());
            for (long id : List.of(there, back)) {
                map.await(e -> {
                    if (e.has("yaw_deg")) {
                        yaws.add(e.get("yaw_deg").asDouble());
                    }
                    return e.path("request").asLong() == id && e.path("kind").asText().equals("service_completed");
                }, 180_000);
            }
        }
        yaws.add(server.get("/api/robot", nurse).body().get("yaw_deg").asDouble());
        List<Double> out = yaws.stream().filter(y -> !(y > -180 && y <= 180)).toList();
        assertTrue(out.isEmpty(), "headings out of (-180, 180]: " + out);
        double unwrapped = 0;
        double widest = 0;
        for (int i = 1; i < yaws.size(); i++) {
            unwrapped += Math.IEEEremainder(yaws.get(i) - yaws.get(i - 1), 360);
            widest = Math.max(widest, Math.abs(yaws.get(0) + unwrapped));
        }
        assertTrue(widest > 180, "the robot never turned past a half turn (" + widest + " deg from 0 over "
                + yaws.size() + " poses): the range was not put to the test");
    }

    @Test
    void anyoneMayBrakeOnlyTheStaffRelease() throws Exception {
        TestServer.Reply b;
        try (EventStreamClient bedside = new EventStreamClient(server, patient).awaitConnected()) {
            b = server.post("/api/robot/brake", patient, null);
            // The brake names nobody: a patient's panel shows it (access_policy:public_event/1).
            bedside.await(e -> e.get("kind").asText().equals("braked"), 10_000);
        }
        assertEquals(200, b.status(), b.raw());
        assertEquals("BRAKED", b.body().get("state").asText());
        TestServer.Reply r = server.post("/api/robot/release", patient, null);
        assertEquals(403, r.status());
        assertEquals("no_rule_allows", r.body().get("rule").asText());
        TestServer.Reply ok = server.post("/api/robot/release", nurse, null);
        assertEquals(200, ok.status(), ok.raw());
        assertEquals("IN_SERVICE", ok.body().get("state").asText());
    }

    @Test
    void badInputGetsItsStatusAndOneSentenceAndChangesNothing() throws Exception {
        int before = server.get("/api/requests", manager).body().size();
        List<String> wrong = new ArrayList<>();
        check(wrong, 400, server.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\","));
        check(wrong, 400, server.post("/api/requests", nurse, "[1,2]"));
        check(wrong, 400, server.post("/api/requests", nurse, ""));
        check(wrong, 400, server.post("/api/requests", nurse, "{\"service\":\"provideInfo\",\"for\":\"p02\","
                + "\"from\":\"femaleWard\",\"to\":\"maleWard\",\"colour\":\"red\"}"));
        check(wrong, 400, server.post("/api/requests", nurse, "{\"service\":\"provideInfo\"}"));
        check(wrong, 400, server.post("/api/requests", nurse, "{\"service\":1,\"for\":\"p02\"}"));
        check(wrong, 400, server.post("/api/requests", nurse, "{\"service\":\"provideInfo\",\"for\":\"p02\"}"));
        check(wrong, 400, server.post("/api/requests", nurse, "{\"service\":\"provideInfo\",\"for\":\"p02\","
                + "\"from\":\"femaleWard\",\"to\":\"maleWard\",\"item\":{\"category\":\"Mail\"}}"));
        check(wrong, 401, server.post("/api/login", null, "{\"user\":\"n01\",\"secret\":\"" + "x".repeat(100)
                + "\"}"));
        check(wrong, 413, server.post("/api/requests", nurse, "{\"service\":\"" + "x".repeat(20_000) + "\"}"));
        check(wrong, 401, server.post("/api/requests", null, request("provideInfo", "p02", "femaleWard", "maleWard")));
        check(wrong, 401, server.post("/api/requests", "not-a-token", request("provideInfo", "p02", "femaleWard",
                "maleWard")));
        check(wrong, 422, submit(nurse, "deliverMedicine", "p02", "nursesRoom", "femalWard"));
        check(wrong, 422, submit(nurse, "deliverMedicine", "p99", "nursesRoom", "femaleWard"));
        check(wrong, 422, submit(nurse, "fetchCoffee", "p02", "nursesRoom", "femaleWard"));
        check(wrong, 400, server.post("/api/requests/abc/cancel", nurse, null));
        check(wrong, 404, server.post("/api/requests/99999/cancel", nurse, null));
        check(wrong, 404, server.get("/api/no-such-thing", nurse));
        assertTrue(wrong.isEmpty(), String.join("\n", wrong));
        assertEquals(before, server.get("/api/requests", manager).body().size(), "a bad call changed the requests");
    }

    @Test
    void aTypoGetsItsDidYouMeanAndMalformedJsonASentenceOfItsOwn() throws Exception {
        TestServer.Reply service = submit(nurse, "medicin", "p02", "nursesRoom", "femaleWard");
        assertEquals(422, service.status(), service.raw());
        assertTrue(service.body().get("error").asText().startsWith("unknown service 'medicin': did you mean medicine"
                + " (deliverMedicine)? The robot provides "), service.raw());
        TestServer.Reply place = submit(nurse, "deliverMedicine", "p02", "nursesRoom", "femalWard");
        assertEquals(422, place.status(), place.raw());
        assertEquals("no place 'femalWard' in hospital.world; did you mean femaleWard (Female Ward, 109)?",
                place.body().get("error").asText());
        TestServer.Reply person = submit(nurse, "deliverMedicine", "p0", "nursesRoom", "femaleWard");
        assertEquals(422, person.status(), person.raw());
        assertTrue(person.body().get("error").asText().startsWith("nobody is 'p0'; did you mean p01, p02, p03 or"),
                person.raw());
        for (String broken : List.of("{\"service\":\"deliverMedicine\",", "{\"service\" \"x\"}", "{'service':1}")) {
            TestServer.Reply r = server.post("/api/requests", nurse, broken);
            String error = r.body().get("error").asText();
            assertEquals(400, r.status(), r.raw());
            assertTrue(error.startsWith("the body is not valid JSON"), error);
            // Jackson's own words ("Unexpected character", "marker", "Source: REDACTED") are not the person's.
            for (String library : List.of("Unexpected", "marker", "Source", "REDACTED", "Jackson", "token")) {
                assertFalse(error.contains(library), error);
            }
        }
    }

    private static void check(List<String> wrong, int status, TestServer.Reply r) {
        if (r.status() != status || r.body() == null || !r.body().hasNonNull("error")
                || r.body().get("error").asText().isBlank() || r.raw().contains("Exception")) {
            wrong.add("expected " + status + " with one sentence, got " + r.status() + " " + r.raw());
        }
    }

    @Test
    void twoPanelsSeeTheSameEventsAndAPatientsPanelNoOtherPatients() throws Exception {
        try (EventStreamClient station = new EventStreamClient(server, nurse).awaitConnected();
                EventStreamClient office = new EventStreamClient(server, doctor).awaitConnected();
                EventStreamClient bedside = new EventStreamClient(server, patient).awaitConnected()) {
            TestServer.Reply r = submit(doctor, "guidePatient", "p03", "doctorsRoom", "vipCabin");
            assertEquals(201, r.status(), r.raw());
            long id = r.body().get("id").asLong();
            JsonNode a = station.await(e -> e.path("request").asLong() == id, 10_000);
            JsonNode b = office.await(e -> e.path("request").asLong() == id, 10_000);
            assertEquals(a, b, "the two panels saw different events");
            assertTrue(a.get("text").asText().contains("doctor A. Matin"), a.toString());
            for (JsonNode e : bedside.drain(500)) {
                assertFalse(e.path("request").asLong() == id, "p02's panel saw p03's request: " + e);
                assertFalse(e.get("kind").asText().equals("plan"), "a plan names every patient: " + e);
            }
            // It is told that something changed, with nothing of what: its panel reads its own lists again.
            assertTrue(bedside.changed.get() > 0, "p02's panel was not told that its lists may have changed");
        }
    }

    @Test
    void aRequestGoesThroughItsStatesToCompletedAndTheJournalHasThem() throws Exception {
        TestServer.Reply r = submit(nurse, "provideInfo", "p01", "receptionRoom", "intensiveCareUnit");
        long id = r.body().get("id").asLong();
        try (EventStreamClient panel = new EventStreamClient(server, nurse).awaitConnected()) {
            assertEquals(200, server.post("/api/robot/start", nurse, null).status());
            panel.await(e -> e.path("request").asLong() == id && e.get("kind").asText().equals("service_started"),
                    120_000);
            // While it serves p01, p02's panel is not told for whom or what.
            for (int i = 0; i < 5; i++) {
                JsonNode seen = server.get("/api/robot", patient).body();
                assertFalse(seen.get("activity").asText().contains("p01") || seen.path("serving").asLong() == id,
                        seen.toString());
            }
            panel.await(e -> e.path("request").asLong() == id && e.get("kind").asText().equals("service_completed"),
                    120_000);
        }
        String state = null;
        for (JsonNode q : server.get("/api/requests", nurse).body()) {
            if (q.get("id").asLong() == id) {
                state = q.get("state").asText();
            }
        }
        assertEquals("completed", state);
        List<String> history = new ArrayList<>();
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + data.resolve("kbh.sqlite"));
                ResultSet rs = c.createStatement().executeQuery("SELECT state FROM request_states WHERE request_id = "
                        + id + " ORDER BY seq")) {
            while (rs.next()) {
                history.add(rs.getString(1));
            }
        }
        assertEquals(List.of("accepted", "scheduled", "in_service", "completed"), dedupe(history));
    }

    private static List<String> dedupe(List<String> states) {
        List<String> out = new ArrayList<>();
        for (String s : states) {
            if (out.isEmpty() || !out.get(out.size() - 1).equals(s)) {
                out.add(s);
            }
        }
        return out;
    }

    @Test
    void cancellingFollowsThePolicyBase() throws Exception {
        TestServer.Reply r = submit(nurse, "deliverMedicine", "p02", "supportRoom", "femaleWard");
        long id = r.body().get("id").asLong();
        TestServer.Reply no = server.post("/api/requests/" + id + "/cancel", patient, null);
        assertEquals(403, no.status(), no.raw());
        assertEquals("may_cancel/2", no.body().get("rule").asText());
        TestServer.Reply yes = server.post("/api/requests/" + id + "/cancel", nurse, null);
        assertEquals(200, yes.status(), yes.raw());
        assertEquals("cancelled", yes.body().get("state").asText());
        assertEquals(409, server.post("/api/requests/" + id + "/cancel", nurse, null).status());
    }

    @Test
    void theAuditLogRecordsRefusalsWithTheirRuleForTheManagerOnly() throws Exception {
        submit(patient, "deliverMedicine", "p02", "nursesRoom", "femaleWard");
        TestServer.Reply a = server.get("/api/audit?last=1000", manager);
        assertEquals(200, a.status());
        boolean found = false;
        for (JsonNode line : a.body()) {
            found |= "p02".equals(line.path("user").asText()) && "refused".equals(line.path("outcome").asText())
                    && "category_may_request".equals(line.path("rule").asText());
        }
        assertTrue(found, "no refused line with its rule in " + a.raw());
        long id = submit(nurse, "deliverMedicine", "p02", "drugStore", "femaleWard").body().get("id").asLong();
        // An accepted request's line is written in the request's own transaction, with its resolved service.
        String allowed = "request " + id + ": deliverMedicine for p02";
        boolean logged = false;
        for (JsonNode line : server.get("/api/audit?last=1000", manager).body()) {
            logged |= "n01".equals(line.path("user").asText()) && "allowed".equals(line.path("outcome").asText())
                    && "request".equals(line.path("action").asText()) && allowed.equals(line.path("detail").asText());
        }
        assertTrue(logged, "no allowed line '" + allowed + "'");
        assertEquals(403, server.get("/api/audit", nurse).status());
        assertEquals(400, server.get("/api/audit?last=-3", manager).status());
    }

    @Test
    void aSecondServerOnTheSameDataFolderIsRefused() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int code = new CommandLine(new ServeCommand(new PrintStream(out, true, StandardCharsets.UTF_8)))
                .execute("--data", data.toString(), "--port", "0");
        assertEquals(2, code);
        String said = out.toString(StandardCharsets.UTF_8);
        assertTrue(said.contains("is in use by another kbh serve"), said);
    }

    @Test
    void repeatedFailedLogInsLockTheAccount() throws Exception {
        assertEquals(201, server.post("/api/users", manager, "{\"user\":\"p05\",\"secret\":\"patient-secret-5\"}")
                .status());
        for (int i = 0; i < 5; i++) {
            assertEquals(401, server.post("/api/login", null, "{\"user\":\"p05\",\"secret\":\"guess" + i + "xx\"}")
                    .status());
        }
        TestServer.Reply locked = server.post("/api/login", null, "{\"user\":\"p05\",\"secret\":\"patient-secret-5\"}");
        assertEquals(429, locked.status(), locked.raw());
        assertNotNull(locked.body().get("error"));
        // The manager lifts the lock by setting a new secret.
        assertEquals(204, server.put("/api/users/p05/secret", manager, "{\"user\":\"p05\",\"secret\":\"fresh-secret-5\"}")
                .status());
        assertEquals(200, server.post("/api/login", null, "{\"user\":\"p05\",\"secret\":\"fresh-secret-5\"}").status());
    }
}
