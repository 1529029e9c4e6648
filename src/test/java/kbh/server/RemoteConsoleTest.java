package kbh.server;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.regex.Pattern;
import kbh.cli.ConsoleCommand;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * Two {@code kbh console --connect} panels on one server, a nurses' station
 * and a doctor's office: the nurse's request shows in the doctor's plan, and
 * both print the same events of the robot serving it.
 */
class RemoteConsoleTest {
    private static TestServer server;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-remote-console"), "--speed", "20");
        String manager = server.manager();
        server.addAndLogin(manager, "n01", "nurse-secret-1");
        server.addAndLogin(manager, "d01", "doctor-secret-1");
    }

    @AfterAll
    static void stop() throws Exception {
        server.close();
    }

    /** Runs a console on a script; its output grows in out while it runs. */
    private static CompletableFuture<Integer> console(String script, ByteArrayOutputStream out) {
        ConsoleCommand c = new ConsoleCommand(new ByteArrayInputStream(script.getBytes(StandardCharsets.UTF_8)),
                new PrintStream(out, true, StandardCharsets.UTF_8));
        return CompletableFuture.supplyAsync(() -> new CommandLine(c).execute("--connect",
                "http://127.0.0.1:" + server.port));
    }

    @Test
    void aNursesStationAndADoctorsOfficeSeeTheSamePlanAndEvents() throws Exception {
        ByteArrayOutputStream station = new ByteArrayOutputStream();
        CompletableFuture<Integer> nurse = console("login n01\nnurse-secret-1\n"
                + "request medicine p02 nursesRoom femaleWard\nwait\nquit\n", station);
        long deadline = System.currentTimeMillis() + 30_000;
        while (!station.toString(StandardCharsets.UTF_8).contains("request 1 accepted")) {
            assertTrue(System.currentTimeMillis() < deadline, "the nurse's request was not taken: " + station);
            Thread.sleep(20);
        }
        ByteArrayOutputStream office = new ByteArrayOutputStream();
        CompletableFuture<Integer> doctor = console("login d01\ndoctor-secret-1\nstatus\nstart\nwait\nquit\n", office);
        doctor.get(90, TimeUnit.SECONDS);
        nurse.get(90, TimeUnit.SECONDS);
        String d = office.toString(StandardCharsets.UTF_8);
        String n = station.toString(StandardCharsets.UTF_8);
        assertTrue(d.contains("plan: request 1 (nurse A. Mim: deliverMedicine nursesRoom -> femaleWard)"), d);
        assertTrue(!d.contains("doctor-secret-1") && !n.contains("nurse-secret-1"), "a secret was echoed");
        for (String event : new String[] {"Execution of nurse A. Mim's request 1 (service #1, deliver medicine)"
                + " started", "At femaleWard: hand the medicine to p02", "Service #1 completed"}) {
            assertTrue(n.contains(event), "the nurses' station missed: " + event + "\n" + n);
            assertTrue(d.contains(event), "the doctor's office missed: " + event + "\n" + d);
        }
        // The same event at the same simulated time on both panels.
        var m = Pattern.compile("\\[(\\d\\d:\\d\\d:\\d\\d)\\] Service #1 completed").matcher(n);
        assertTrue(m.find());
        assertTrue(d.contains("[" + m.group(1) + "] Service #1 completed"), d);
    }

    @Test
    void aWrongSecretOrNoServerGetsOneSentence() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        console("login n01\nnot-the-secret\nquit\n", out).get(30, TimeUnit.SECONDS);
        assertTrue(out.toString(StandardCharsets.UTF_8).contains("could not login: wrong user or secret"), out.toString());
        ByteArrayOutputStream none = new ByteArrayOutputStream();
        ConsoleCommand c = new ConsoleCommand(new ByteArrayInputStream(new byte[0]),
                new PrintStream(none, true, StandardCharsets.UTF_8));
        int code = new CommandLine(c).execute("--connect", "http://127.0.0.1:1");
        assertTrue(code == 3 && none.toString(StandardCharsets.UTF_8).contains("is kbh serve running there?"),
                code + " " + none);
    }
}
