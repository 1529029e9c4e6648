package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.ResultSet;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import kbh.server.store.PostgresCluster;
import org.junit.jupiter.api.Test;

/**
 * Issue 25's test of many processes: three {@code kbh serve --store postgresql://... --robot rN} processes, one
 * robot each, share one PostgreSQL database (a cluster of the test's own) while a client posts requests to
 * whichever is up; the processes are killed with SIGKILL at random moments, 20 times, and started again (a robot
 * started again under its name returns what its predecessor held to the pool at once); then r3 is killed while it
 * holds requests and stays down, so that what it held goes back only when its leases run out, and r1 and r2 serve
 * it. Every request that got its 201 is completed, exactly once.
 */
class FleetOnPostgresqlTest {
    private static final int KILLS = 20;
    private static final int REQUESTS = 30;
    private static final List<String> PLACES = List.of("femaleWard", "maleWard", "receptionRoom", "dinningRoom",
            "doctorsRoom", "vipCabin", "drugStore", "supportRoom", "diagnosticLab", "intensiveCareUnit");

    /** A robot's process, as the client knows it: its child (null while it starts again) and the nurse's token. */
    private static final class Robot {
        final String name;
        volatile ServeChild child;
        volatile String token;

        Robot(String name) {
            this.name = name;
        }
    }

    @Test
    void everyAcceptedRequestIsCompletedOnceWhileProcessesAreKilled() throws Exception {
        Random random = new Random(25);
        Path world = Files.createTempFile("kbh-fleet-3", ".world");
        Files.writeString(world, kbh.bench.FleetBenchmark.fleetWorld(3));
        try (PostgresCluster pg = new PostgresCluster()) {
            String url = pg.newDatabase();
            String db = url.substring(url.lastIndexOf('/') + 1);
            List<Robot> robots = List.of(new Robot("r1"), new Robot("r2"), new Robot("r3"));
            List<ServeChild> started = new ArrayList<>();
            String secret = null;
            for (Robot r : robots) { // one after another: the first makes the manager and says its secret
                r.child = start(url, r.name, world);
                started.add(r.child);
                secret = secret != null ? secret : r.child.secret;
            }
            try {
                ServeChild first = robots.get(0).child;
                String manager = first.call("POST", "/api/login", null, "{\"user\":\"manager\",\"secret\":\"" + secret
                        + "\"}").body().get("token").asText();
                assertEquals(201, first.call("POST", "/api/users", manager, "{\"user\":\"n01\",\"secret\":"
                        + "\"nurse-secret-1\"}").status());
                for (Robot r : robots) {
                    logIn(r);
                    assertEquals(200, r.child.call("POST", "/api/robot/start", r.token, null).status());
                }
                Set<Long> accepted = new TreeSet<>();
                int kills = 0;
                int posted = 0;
                while (kills < KILLS || posted < REQUESTS) {
                    // Between two kills, a request or two to a robot that is up (the same key again if the answer
                    // was lost: the database has it or not).
                    for (int i = 0; i < 1 + random.nextInt(2) && posted < REQUESTS; i++) {
                        Long id = post(robots, random, "k-" + posted);
                        if (id != null) {
                            accepted.add(id);
                        }
                        posted++;
                    }
                    if (kills < KILLS) {
                        Thread.sleep(200 + random.nextInt(1200)); // the robots drive meanwhile
                        Robot victim = robots.get(random.nextInt(robots.size()));
                        victim.child.kill();
                        kills++;
                        victim.child = start(url, victim.name, world);
                        started.add(victim.child);
                        logIn(victim);
                    }
                }
                // Last, r3 is killed while it holds requests and is not started again: what it held goes back to the
                // pool only when its leases run out, and r1 and r2 serve it.
                Robot last = robots.get(2);
                List<Long> held = List.of();
                long until = System.nanoTime() + 120_000_000_000L;
                while (held.isEmpty() && System.nanoTime() < until) {
                    Long id = post(robots, random, "k-last-" + posted++);
                    if (id != null) {
                        accepted.add(id);
                    }
                    held = heldBy(pg, db, last.name);
                }
                assertTrue(!held.isEmpty(), "r3 never held a request to be killed with");
                last.child.kill();
                java.time.Instant killedAt = java.time.Instant.now();
                kills++;
                robots = List.of(robots.get(0), robots.get(1));
                assertTrue(accepted.size() >= REQUESTS / 2, "too few requests were taken: " + accepted);
                Map<Long, Integer> completions = awaitCompleted(pg, db, accepted);
                Map<Long, Integer> notOnce = new TreeMap<>();
                completions.forEach((id, n) -> {
                    if (n != 1) {
                        notOnce.put(id, n);
                    }
                });
                assertTrue(notOnce.isEmpty(), "requests completed other than once (id=times): " + notOnce);
                assertEquals(accepted, completions.keySet(), "the requests that got a 201");
                assertEquals(KILLS + 1, kills);
                for (long id : held) {
                    // Measured, not asserted (no test times anything): how long its lease kept it from the others.
                    System.out.println("FleetOnPostgresqlTest: request " + id + " of the killed r3 taken again "
                            + java.time.Duration.between(killedAt, java.time.Instant.parse(lastTakenAt(pg, db, id)))
                            .toMillis() + " ms after the kill");
                    List<String> takers = reasons(pg, db, id);
                    assertTrue(takers.get(takers.size() - 1).matches("taken by r[12]"), "request " + id + ", held by"
                            + " r3 when it was killed, was not served by r1 or r2: " + takers);
                }
                // The kills hit robots at work: requests were taken again after the robot that held them died.
                int takenAgain = 0;
                try (Connection c = pg.connect(db); ResultSet rs = c.createStatement().executeQuery("SELECT COUNT(*)"
                        + " FROM (SELECT request_id FROM request_states WHERE reason LIKE 'taken by %' GROUP BY"
                        + " request_id HAVING COUNT(*) > 1) AS again")) {
                    rs.next();
                    takenAgain = rs.getInt(1);
                }
                System.out.println("FleetOnPostgresqlTest: " + kills + " kills, " + accepted.size() + " requests"
                        + " taken, each completed once; " + takenAgain + " taken again after their robot was killed");
                assertTrue(takenAgain > 0, "no kill found a robot holding a request: the test tested nothing");
            } finally {
                for (ServeChild c : started) {
                    c.kill();
                }
            }
        }
    }

    /**
     * The fleet policy decides across processes: a medicine posted at r2's process is reserved for r1 (the only
     * locked drawer), in the policy's words; with r1 braked a new request goes to r2 and says why; the medicine
     * stays with the braked r1, which no other robot may stand in for. Then any process withdraws any request: one
     * r2 holds at r1's server, one no robot may take at r2's server, the braked r1's at r2's server; and a cancel
     * asked of a process that does not answer (SIGSTOP) is a 503 that withdrew nothing.
     */
    @Test
    void theFleetPolicyNamesTheRobotAcrossProcesses() throws Exception {
        try (PostgresCluster pg = new PostgresCluster()) {
            String url = pg.newDatabase();
            String db = url.substring(url.lastIndexOf('/') + 1);
            Robot r1 = new Robot("r1");
            Robot r2 = new Robot("r2");
            try {
                standingWithANurse(url, r1, r2);
                await(() -> pool(pg, db, "SELECT COUNT(*) FROM fleet_robots").equals("2"), "both robots report");
                TestServer.Reply medicine = r2.child.call("POST", "/api/requests", r2.token, "{\"service\":"
                        + "\"deliverMedicine\",\"for\":\"p02\",\"from\":\"nursesRoom\",\"to\":\"femaleWard\"}");
                assertEquals(201, medicine.status(), medicine.raw());
                long m = medicine.body().get("id").asLong();
                assertEquals("r1", medicine.body().path("robot").asText(), medicine.raw());
                assertTrue(medicine.body().path("reason").asText().startsWith("request " + m + " went to r1: r2 has"
                        + " no locked drawer"), medicine.raw());
                await(() -> reasons(pg, db, m).contains("taken by r1"), "r1 takes the medicine reserved for it");

                // r1 alone: STOP (POST /api/robot/brake) would brake r2 too, through its process.
                assertEquals(200, r1.child.call("POST", "/api/robots/r1/brake", r1.token, null).status());
                await(() -> "braked".equals(pool(pg, db, "SELECT stopped_why FROM fleet_robots WHERE name = 'r1'")),
                        "r1 reports that it is braked");
                TestServer.Reply info = r1.child.call("POST", "/api/requests", r1.token, "{\"service\":\"provideInfo\","
                        + "\"for\":\"p03\",\"from\":\"femaleWard\",\"to\":\"maleWard\"}");
                assertEquals(201, info.status(), info.raw());
                long i = info.body().get("id").asLong();
                assertEquals("r2", info.body().path("robot").asText(), info.raw());
                assertTrue(info.body().path("reason").asText().contains("r1 is stopped (braked)"), info.raw());
                await(() -> reasons(pg, db, i).contains("taken by r2"), "r2 takes the information request");
                // r2 has claimed since r1 braked: the medicine is still r1's, never r2's.
                assertEquals(List.of("taken by r1"), reasons(pg, db, m));
                assertEquals("r1", pool(pg, db, "SELECT lease_robot FROM requests WHERE id = " + m));

                // Any process shows every robot's plan and why: r2's, with the information request, at r1's server.
                await(() -> planOrder(r1, "r2").contains(i), "r1's server shows r2's plan with request " + i);
                assertEquals(List.of("r1", "r2"), planRobots(r1));
                await(() -> whyAbout(r1, i).stream().anyMatch(line -> line.startsWith("r2: ")),
                        "r1's server explains r2's plan of request " + i);

                // Any process withdraws any request: r2's at r1's server, through r2's process...
                cancelled(r1, i);
                await(() -> "cancelled".equals(pool(pg, db, "SELECT state FROM requests WHERE id = " + i)),
                        "r2's journal records the cancel asked at r1's server");
                // ...one no robot may take now (r1 is braked, r2 has no drawer) in the database, at r2's server...
                TestServer.Reply unheld = r2.child.call("POST", "/api/requests", r2.token, "{\"service\":"
                        + "\"deliverMedicine\",\"for\":\"p01\",\"from\":\"nursesRoom\",\"to\":\"maleWard\"}");
                assertEquals(201, unheld.status(), unheld.raw());
                long u = unheld.body().get("id").asLong();
                assertTrue(unheld.body().path("reason").asText().startsWith("no robot may take request " + u),
                        unheld.raw());
                cancelled(r2, u);
                assertEquals("cancelled by n01", pool(pg, db, "SELECT reason FROM requests WHERE id = " + u));
                // ...and the medicine the braked r1 holds, at r2's server, through r1's process.
                cancelled(r2, m);
                await(() -> "cancelled".equals(pool(pg, db, "SELECT state FROM requests WHERE id = " + m)),
                        "r1's journal records the cancel asked at r2's server");

                // A process that does not answer (stopped by SIGSTOP): a 503, and the request is not withdrawn.
                TestServer.Reply more = r1.child.call("POST", "/api/requests", r1.token, "{\"service\":"
                        + "\"provideInfo\",\"for\":\"p01\",\"from\":\"maleWard\",\"to\":\"femaleWard\"}");
                assertEquals(201, more.status(), more.raw());
                long k = more.body().get("id").asLong();
                await(() -> reasons(pg, db, k).contains("taken by r2"), "r2 takes the new information request");
                signal("STOP", r2.child);
                try {
                    TestServer.Reply silent = r1.child.call("POST", "/api/requests/" + k + "/cancel", r1.token, null);
                    assertEquals(503, silent.status(), silent.raw());
                    assertTrue(silent.raw().contains("not done, and no longer asked"), silent.raw());
                } finally {
                    signal("CONT", r2.child);
                }
                assertNotEquals("cancelled", pool(pg, db, "SELECT state FROM requests WHERE id = " + k));

                // A braked robot's request goes where the fleet policy says, with its words, across processes.
                assertEquals(200, r1.child.call("POST", "/api/robots/r1/release", r1.token, null).status());
                await(() -> pool(pg, db, "SELECT stopped_why FROM fleet_robots WHERE name = 'r1'") == null,
                        "r1 reports that it is released");
                TestServer.Reply guide = r2.child.call("POST", "/api/requests", r2.token, "{\"service\":"
                        + "\"provideInfo\",\"for\":\"p02\",\"from\":\"receptionRoom\",\"to\":\"dinningRoom\"}");
                assertEquals(201, guide.status(), guide.raw());
                long g = guide.body().get("id").asLong();
                String first = guide.body().get("robot").asText();
                String other = first.equals("r1") ? "r2" : "r1";
                Robot at = first.equals("r1") ? r1 : r2;
                await(() -> reasons(pg, db, g).contains("taken by " + first), first + " takes request " + g);
                assertEquals(200, at.child.call("POST", "/api/robots/" + first + "/brake", at.token, null).status());
                await(() -> column(pg, db, "SELECT reason FROM request_states WHERE request_id = ? ORDER BY seq", g)
                        .stream().anyMatch(x -> x != null && x.startsWith("request " + g + " went to " + other + ": "
                                + first + " is stopped (braked")), "the fleet policy hands request " + g + " to "
                        + other + ", in its words");
                await(() -> reasons(pg, db, g).contains("taken by " + other), other + " takes it");
            } finally {
                for (Robot r : List.of(r1, r2)) {
                    if (r.child != null) {
                        r.child.kill();
                    }
                }
            }
        }
    }

    /**
     * Any process's panels show and brake the whole fleet: r1's server lists r2 where r2's own server puts it,
     * brakes r2 through r2's process (r2's server then says so), and a STOP at r2's server brakes both; r1's
     * release releases both; a pose event at r1's server carries both robots.
     */
    @Test
    void anyProcessShowsAndBrakesTheWholeFleet() throws Exception {
        try (PostgresCluster pg = new PostgresCluster()) {
            String url = pg.newDatabase();
            Robot r1 = new Robot("r1");
            Robot r2 = new Robot("r2");
            try {
                standingWithANurse(url, r1, r2);
                await(() -> names(r1).equals(List.of("r1", "r2")) && names(r2).equals(List.of("r2", "r1")),
                        "each server lists its own robot, then the other process's");
                com.fasterxml.jackson.databind.JsonNode seen = robot(r1, "r2");
                com.fasterxml.jackson.databind.JsonNode own = robot(r2, "r2");
                assertEquals(own.get("x").asDouble(), seen.get("x").asDouble(), 0.01, seen + " / " + own);
                assertEquals(own.get("y").asDouble(), seen.get("y").asDouble(), 0.01, seen + " / " + own);

                TestServer.Reply brake = r1.child.call("POST", "/api/robots/r2/brake", r1.token, null);
                assertEquals(200, brake.status(), brake.raw());
                assertEquals("r2: braked", brake.body().get("message").asText(), brake.raw());
                assertTrue(brake.body().get("done").asBoolean(), brake.raw());
                assertEquals("BRAKED", robot(r2, "r2").get("state").asText(), "r2's own server");
                assertNotEquals("BRAKED", robot(r1, "r1").get("state").asText(), "only r2 was braked");

                TestServer.Reply stop = r2.child.call("POST", "/api/robot/brake", r2.token, null);
                assertEquals(200, stop.status(), stop.raw());
                assertEquals("r2: the robot is already braked; r1: braked", stop.body().get("message").asText(),
                        stop.raw());
                assertEquals("BRAKED", robot(r1, "r1").get("state").asText(), "STOP at r2's server braked r1");

                TestServer.Reply release = r1.child.call("POST", "/api/robot/release", r1.token, null);
                assertEquals(200, release.status(), release.raw());
                assertEquals("r1: released; r2: released", release.body().get("message").asText(), release.raw());
                assertNotEquals("BRAKED", robot(r2, "r2").get("state").asText());

                TestServer.Reply unknown = r1.child.call("POST", "/api/robots/r9/brake", r1.token, null);
                assertEquals(404, unknown.status(), unknown.raw());
                assertTrue(unknown.raw().contains("the robots are r1, r2"), unknown.raw());

                com.fasterxml.jackson.databind.JsonNode pose = firstPose(r1);
                List<String> drawn = new ArrayList<>();
                pose.get("robots").forEach(r -> drawn.add(r.get("name").asText()));
                assertEquals(List.of("r1", "r2"), drawn, pose.toString());
            } finally {
                for (Robot r : List.of(r1, r2)) {
                    if (r.child != null) {
                        r.child.kill();
                    }
                }
            }
        }
    }

    /** @return the first pose event of a process's event stream (the web panel's map reads them, ten a second) */
    private static com.fasterxml.jackson.databind.JsonNode firstPose(Robot at) throws Exception {
        var req = java.net.http.HttpRequest.newBuilder(java.net.URI.create("http://127.0.0.1:" + at.child.port
                + "/api/events?token=" + at.token + "&pose=1")).header("Accept", "text/event-stream").build();
        var resp = java.net.http.HttpClient.newHttpClient().sendAsync(req,
                java.net.http.HttpResponse.BodyHandlers.ofLines()).get(30, java.util.concurrent.TimeUnit.SECONDS);
        try (java.util.stream.Stream<String> lines = resp.body()) {
            boolean pose = false;
            for (String line : (Iterable<String>) lines::iterator) {
                if (line.startsWith("event:")) {
                    pose = line.substring(6).trim().equals("pose");
                } else if (pose && line.startsWith("data:")) {
                    return TestServer.JSON.readTree(line.substring(5));
                }
            }
        }
        throw new AssertionError("the event stream ended without a pose event");
    }

    /**
     * Starts r1's and r2's processes on the hospital's fleet world, --speed 1 and no Start Service (the robots take
     * requests and stand, so nothing ends under the test), adds the nurse n01 and logs her in at both.
     */
    private static void standingWithANurse(String url, Robot r1, Robot r2) throws Exception {
        Path world = kbh.util.KbhHome.worlds().resolve("hospital-fleet.world");
        r1.child = start(url, "r1", world, "1");
        r2.child = start(url, "r2", world, "1");
        String manager = r1.child.call("POST", "/api/login", null, "{\"user\":\"manager\",\"secret\":\""
                + r1.child.secret + "\"}").body().get("token").asText();
        assertEquals(201, r1.child.call("POST", "/api/users", manager, "{\"user\":\"n01\",\"secret\":"
                + "\"nurse-secret-1\"}").status());
        logIn(r1);
        logIn(r2);
    }

    /** @return the order of one robot's plan, as a process's server gives the fleet's plan */
    private static List<Long> planOrder(Robot at, String robot) throws Exception {
        List<Long> out = new ArrayList<>();
        for (com.fasterxml.jackson.databind.JsonNode p : at.child.call("GET", "/api/plan", at.token, null).body()
                .path("robots")) {
            if (p.get("robot").asText().equals(robot)) {
                p.get("order").forEach(id -> out.add(id.asLong()));
            }
        }
        return out;
    }

    /** @return the robots whose plans a process's server gives, in its order */
    private static List<String> planRobots(Robot at) throws Exception {
        List<String> out = new ArrayList<>();
        at.child.call("GET", "/api/plan", at.token, null).body().path("robots").forEach(p -> out.add(p.get("robot")
                .asText()));
        return out;
    }

    /** @return the lines of a process's why about one request */
    private static List<String> whyAbout(Robot at, long id) throws Exception {
        List<String> out = new ArrayList<>();
        for (com.fasterxml.jackson.databind.JsonNode a : at.child.call("GET", "/api/why", at.token, null).body()
                .path("about")) {
            if (a.get("request").asLong() == id) {
                a.get("lines").forEach(line -> out.add(line.asText()));
            }
        }
        return out;
    }

    /** Sends a signal (STOP, CONT) to a robot's process. */
    private static void signal(String name, ServeChild child) throws Exception {
        assertEquals(0, new ProcessBuilder("kill", "-" + name, Long.toString(child.process.pid())).start().waitFor());
    }

    /** Withdraws a request at a process's server, which answers 200 with the request cancelled. */
    private static void cancelled(Robot at, long id) throws Exception {
        TestServer.Reply c = at.child.call("POST", "/api/requests/" + id + "/cancel", at.token, null);
        assertEquals(200, c.status(), "cancel " + id + " at " + at.name + "'s server: " + c.raw());
        assertEquals("cancelled", c.body().get("state").asText(), c.raw());
    }

    /** @return the robots a process's server lists, in its order */
    private static List<String> names(Robot at) throws Exception {
        List<String> out = new ArrayList<>();
        at.child.call("GET", "/api/robots", at.token, null).body().forEach(r -> out.add(r.get("name").asText()));
        return out;
    }

    /** @return one robot as a process's server lists it */
    private static com.fasterxml.jackson.databind.JsonNode robot(Robot at, String name) throws Exception {
        for (com.fasterxml.jackson.databind.JsonNode r : at.child.call("GET", "/api/robots", at.token, null).body()) {
            if (r.get("name").asText().equals(name)) {
                return r;
            }
        }
        throw new AssertionError(at.name + "'s server does not list " + name);
    }

    /** @return the first column of the query's first row, as text, or null */
    private static String pool(PostgresCluster pg, String db, String sql) throws Exception {
        try (Connection c = pg.connect(db); ResultSet rs = c.createStatement().executeQuery(sql)) {
            return rs.next() ? rs.getString(1) : null;
        }
    }

    private interface Check {
        boolean holds() throws Exception;
    }

    /** Waits (a minute at most) until the check holds: the robots' processes renew and claim every 0.4 s. */
    private static void await(Check check, String what) throws Exception {
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (!check.holds()) {
            assertTrue(System.nanoTime() < deadline, "did not happen: " + what);
            Thread.sleep(100);
        }
    }

    /** @return the unfinished requests a robot holds a lease of, by id */
    private static List<Long> heldBy(PostgresCluster pg, String db, String robot) throws Exception {
        return column(pg, db, "SELECT id FROM requests WHERE lease_robot = ? AND state NOT IN ('completed', 'failed',"
                + " 'cancelled') ORDER BY id", robot).stream().map(Long::valueOf).toList();
    }

    /** @return when the request was last taken by a robot, as the journal wrote it */
    private static String lastTakenAt(PostgresCluster pg, String db, long id) throws Exception {
        List<String> at = column(pg, db, "SELECT at FROM request_states WHERE request_id = ? AND reason LIKE"
                + " 'taken by %' ORDER BY seq", id);
        return at.get(at.size() - 1);
    }

    /** @return the reasons of a request's "taken by" state rows, in order */
    private static List<String> reasons(PostgresCluster pg, String db, long id) throws Exception {
        return column(pg, db, "SELECT reason FROM request_states WHERE request_id = ? AND reason LIKE 'taken by %'"
                + " ORDER BY seq", id);
    }

    /** @return the first column of the rows of a query with one parameter, as text */
    private static List<String> column(PostgresCluster pg, String db, String sql, Object arg) throws Exception {
        List<String> out = new ArrayList<>();
        try (Connection c = pg.connect(db); var ps = c.prepareStatement(sql)) {
            ps.setObject(1, arg);
            try (ResultSet rs = ps.executeQuery()) {
                while (rs.next()) {
                    out.add(rs.getString(1));
                }
            }
        }
        return out;
    }

    private static ServeChild start(String url, String robot, Path world) throws Exception {
        return start(url, robot, world, "20");
    }

    private static ServeChild start(String url, String robot, Path world, String speed) throws Exception {
        return new ServeChild(List.of("--store", url, "--robot", robot, "--world", world.toString(), "--kind",
                "hospital", "--port", "0", "--speed", speed));
    }

    private static void logIn(Robot r) throws Exception {
        r.token = r.child.call("POST", "/api/login", null, "{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}")
                .body().get("token").asText();
    }

    /**
     * Posts one information request for a random patient between two random places, with an Idempotency-Key, to a
     * random robot's process; if that process does not answer, the same key goes to another.
     *
     * @return the request's id if it was taken (201), else null (the same request outstanding already: 422)
     */
    private static Long post(List<Robot> robots, Random random, String key) throws Exception {
        String from = PLACES.get(random.nextInt(PLACES.size()));
        String to = PLACES.get((PLACES.indexOf(from) + 1 + random.nextInt(PLACES.size() - 1)) % PLACES.size());
        String body = "{\"service\":\"provideInfo\",\"for\":\"p0" + (1 + random.nextInt(5)) + "\",\"from\":\"" + from
                + "\",\"to\":\"" + to + "\"}";
        for (int attempt = 0; attempt < 10; attempt++) {
            ServeChild c = robots.get(random.nextInt(robots.size())).child;
            Robot r = robots.stream().filter(x -> x.child == c).findFirst().orElseThrow();
            var req = java.net.http.HttpRequest.newBuilder(java.net.URI.create("http://127.0.0.1:" + c.port
                    + "/api/requests")).timeout(java.time.Duration.ofSeconds(30))
                    .header("Authorization", "Bearer " + r.token).header("Content-Type", "application/json")
                    .header("Idempotency-Key", key).POST(java.net.http.HttpRequest.BodyPublishers.ofString(body))
                    .build();
            try {
                var resp = java.net.http.HttpClient.newHttpClient().send(req,
                        java.net.http.HttpResponse.BodyHandlers.ofString());
                if (resp.statusCode() == 201) {
                    return TestServer.JSON.readTree(resp.body()).get("id").asLong();
                }
                assertTrue(resp.statusCode() == 422 && resp.body().contains("asks for this already"), "POST " + body
                        + ": " + resp.statusCode() + " " + resp.body());
                return null;
            } catch (java.io.IOException e) {
                Thread.sleep(200); // killed while it answered: the same key to another robot
            }
        }
        throw new AssertionError("no robot's process took " + body);
    }

    /** @return how often each request was completed, once every one is (three minutes at most) */
    private static Map<Long, Integer> awaitCompleted(PostgresCluster pg, String db, Set<Long> ids) throws Exception {
        long deadline = System.nanoTime() + 240_000_000_000L;
        Map<Long, Integer> done = new TreeMap<>();
        while (System.nanoTime() < deadline) {
            done.clear();
            try (Connection c = pg.connect(db); ResultSet rs = c.createStatement().executeQuery("SELECT request_id,"
                    + " COUNT(*) FROM request_states WHERE state = 'completed' GROUP BY request_id")) {
                while (rs.next()) {
                    if (ids.contains(rs.getLong(1))) {
                        done.put(rs.getLong(1), rs.getInt(2));
                    }
                }
            }
            if (done.keySet().containsAll(ids)) {
                return done;
            }
            Thread.sleep(500);
        }
        throw new AssertionError("not completed in time: " + new TreeSet<>(ids).stream().filter(i -> !done
                .containsKey(i)).toList() + " of " + ids);
    }
}
