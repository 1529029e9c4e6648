package kbh.door;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import kbh.hri.ConsoleRun;
import kbh.planner.KBPlanner;
import kbh.scenario.ScenarioResult;
import kbh.scenario.ScenarioRunner;
import kbh.scenario.ScenarioScript;
import kbh.server.TestServer;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * One Policy-Base, one answer: the same five questions of the bundled hospital folder through each front-end
 * (a scenario script, the console, the HTTP API, the remote console) get the same decision and the same sentence
 * from the Executive Supervisor's one door.
 */
class OneDoorHospitalTest {
    private static final Path WORLD = KbhHome.worlds().resolve("hospital.world");

    @Test
    void aScenarioScript(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("door.scenario");
        Files.writeString(file, "scenario hospital\nworld " + WORLD + "\n"
                + "at 1 request p02 provideInfo p03 femaleWard maleWard\n"
                + "at 1 request p02 guidePatient p03 femaleWard maleWard\n"
                + "at 2 start by p02\n"
                + "at 3 request n01 deliverMedicine p02 nursesRoom femaleWard\n"
                + "at 3 request n01 deliverMedicine p02 nursesRoom 109\n"
                + "at 4 request n01 guidPatient p02 nursesRoom femaleWard\n"
                + "at 5 start\n");
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file),
                new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT), WORLD);
        String timeline = String.join("\n", r.events().stream().map(e -> e.clock() + " " + e.text()).toList());
        DoorQuestions.assertAnswered(timeline.replace("Service request 1 of patient B. Park received",
                "request 1 accepted"));
        assertTrue(timeline.contains("Start refused (" + file + ":5): " + DoorQuestions.PATIENT_STARTS), timeline);
        // The operator's start went through the same door, and the two accepted requests were served.
        assertTrue(r.report().get(0).startsWith("request 1 ") && r.report().get(0).endsWith("completed"),
                String.join("\n", r.report()));
        assertTrue(r.refused(), "a refused request or command gives exit 1");
    }

    @Test
    void aScenarioWhoseOnlyStartIsRefusedEndsWhenItsActionsAreDone(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("nostart.scenario"), "scenario hospital\nworld " + WORLD + "\n"
                + "at 1 request n01 deliverMedicine p02 nursesRoom femaleWard\nat 2 start by p02\n");
        ScenarioResult r = ScenarioRunner.run(ScenarioScript.read(file),
                new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT), WORLD);
        assertTrue(r.events().stream().anyMatch(e -> e.simMillis() == 2_000 && e.text().startsWith("Scenario ended:"
                + " every action is played and none started the robot")), r.events().toString());
        assertTrue(r.completed() && r.refused(), "ended by the script, with a refusal");
    }

    @Test
    void theConsole() {
        String out = ConsoleRun.run("login p02\nrequest info p03 femaleWard maleWard\n"
                + "request guide p03 femaleWard maleWard\n"
                + "start\nlogin n01\nrequest medicine p02 nursesRoom femaleWard\nrequest medicine p02 nursesRoom 109\n"
                + "request guidPatient p02 nursesRoom femaleWard\nquit\nquit\n", "--world", "hospital").output;
        DoorQuestions.assertAnswered(out);
    }

    @Test
    void aPatientMayNotConfirmAnotherPatientsHandOverAtTheDoor() {
        String out = ConsoleRun.run("login n01\nrequest medicine p02 nursesRoom femaleWard\nlogin p03\nreceived 1\n"
                + "login p02\nreceived 1\nquit\nquit\n", "--world", "hospital", "--handovers", "confirmed").output;
        assertTrue(out.contains("p03 may not confirm request 1: a patient sees (and confirms) only the requests by or"
                + " for themselves (rule access_policy:no_rule_allows)"), out);
        // The patient it is for passes the door; the robot is not there yet.
        assertTrue(out.contains("the robot is not waiting at a hand-over of request 1"), out);
    }

    @Test
    void theHttpApi(@TempDir Path data) throws Exception {
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            String manager = server.manager();
            String patient = server.addAndLogin(manager, "p02", "patient-secret-2");
            String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
            List<String> shown = new ArrayList<>();
            TestServer.Reply info = submit(server, patient, "provideInfo", "p03", "femaleWard", "maleWard");
            assertEquals(201, info.status(), info.raw());
            shown.add("request " + info.body().get("id").asLong() + " accepted");
            shown.add(DoorQuestions.refused(submit(server, patient, "guidePatient", "p03", "femaleWard", "maleWard"),
                    403));
            shown.add(DoorQuestions.refused(server.post("/api/robot/start", patient, null), 403));
            assertEquals(201, submit(server, nurse, "deliverMedicine", "p02", "nursesRoom", "femaleWard").status());
            shown.add(DoorQuestions.refused(submit(server, nurse, "deliverMedicine", "p02", "nursesRoom", "109"), 422));
            shown.add(DoorQuestions.refused(submit(server, nurse, "guidPatient", "p02", "nursesRoom", "femaleWard"),
                    422));
            DoorQuestions.assertAnswered(String.join("\n", shown));
        }
    }

    @Test
    void theRemoteConsole(@TempDir Path data) throws Exception {
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            String manager = server.manager();
            server.addAndLogin(manager, "p02", "patient-secret-2");
            server.addAndLogin(manager, "n01", "nurse-secret-1");
            String out = ConsoleRun.run("login p02\npatient-secret-2\nrequest info p03 femaleWard maleWard\n"
                    + "request guide p03 femaleWard maleWard\nstart\nlogin n01\nnurse-secret-1\n"
                    + "request medicine p02 nursesRoom femaleWard\nrequest medicine p02 nursesRoom 109\n"
                    + "request guidPatient p02 nursesRoom femaleWard\nquit\nquit\n",
                    "--connect", "http://127.0.0.1:" + server.port).output;
            DoorQuestions.assertAnswered(out);
        }
    }

    /** Lines typed at both consoles, read by the one form (the setting contract's form/1) and the one door. */
    private static final List<String> FORM_LINES = List.of("request medicine p02",
            "request medicine p02 nursesRoom femaleWard now", "request medicine \"B. Park\" nursesRoom femaleWard",
            "help request");

    @Test
    void bothConsolesReadARequestLineByTheOneFormAndSayTheSame(@TempDir Path data) throws Exception {
        String typed = "login n01\n" + String.join("\n", FORM_LINES) + "\nquit\nquit\n";
        ConsoleRun local = ConsoleRun.run(typed, "--world", "hospital");
        ConsoleRun remote;
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            server.addAndLogin(server.manager(), "n01", "nurse-secret-1");
            remote = ConsoleRun.run(typed.replace("login n01\n", "login n01\nnurse-secret-1\n"), "--connect",
                    "http://127.0.0.1:" + server.port);
        }
        for (String line : FORM_LINES) {
            assertEquals(said(local, line), said(remote, line), line + "\nlocal:\n" + local.output + "\nremote:\n"
                    + remote.output);
        }
        assertEquals(List.of("the request has no FROM: say request SERVICE FOR FROM TO, e.g. request guide n01"
                + " receptionRoom nursesRoom"), said(local, FORM_LINES.get(0)));
        assertEquals(List.of("the request has 5 fields, not 4 ('now' is extra): say request SERVICE FOR FROM TO; put"
                + " a name with spaces in quotes"), said(local, FORM_LINES.get(1)));
        // A person by name is the door's to read, at every front-end.
        assertTrue(said(local, FORM_LINES.get(2)).get(0).startsWith("request 1 accepted: deliverMedicine for p02"),
                local.output);
        assertTrue(said(local, "help request").contains("  FOR: the person served, by id (people lists them)"),
                local.output);
    }

    /** @return the console's answer to a typed line, without the robot's events (they come when they come) */
    private static List<String> said(ConsoleRun run, String typed) {
        return run.answerTo(typed).stream().filter(l -> !l.startsWith("[")).toList();
    }

    @Test
    void theDocumentedConsoleWordWorksOnTheRemoteConsole(@TempDir Path data) throws Exception {
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            server.addAndLogin(server.manager(), "d01", "doctor-secret-1");
            String out = ConsoleRun.run("login d01\ndoctor-secret-1\n"
                    + "request guide p03 femaleWard vipCabin\nquit\nquit\n",
                    "--connect", "http://127.0.0.1:" + server.port).output;
            assertTrue(out.contains("request 1 accepted: guidePatient for p03"), out);
        }
    }


    private static TestServer.Reply submit(TestServer server, String token, String service, String forWhom,
            String from, String to) throws Exception {
        ObjectNode body = TestServer.JSON.createObjectNode().put("service", service).put("for", forWhom)
                .put("from", from).put("to", to);
        return server.post("/api/requests", token, body.toString());
    }

}
