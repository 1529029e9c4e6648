package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.cli.ServeCommand;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * Issue 27's rows 5 and 14 against the real server and its real SQLite file: a data folder on a small tmpfs that
 * fills up, and a second server on a folder whose kbh.lock was deleted.
 */
class StoreUnderAttackTest {
    private static final String REQUEST = "{\"service\":\"deliverMedicine\",\"for\":\"p02\",\"from\":\"nursesRoom\","
            + "\"to\":\"maleWard\"}";

    /** Mounts a 16 MB tmpfs on a new folder, or skips the test where this machine does not allow it. */
    private static Path smallDisk() throws Exception {
        Path dir = Files.createTempDirectory("kbh-full-disk");
        Process p = new ProcessBuilder("mount", "-t", "tmpfs", "-o", "size=16m,mode=0700", "tmpfs", dir.toString())
                .redirectErrorStream(true).start();
        String said = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assumeTrue(p.waitFor() == 0, "this machine does not let the test mount a small tmpfs (" + said.trim()
                + "); the full-disk row is not checked here");
        return dir;
    }

    private static void unmount(Path dir) throws Exception {
        new ProcessBuilder("umount", "-l", dir.toString()).inheritIO().start().waitFor();
    }

    /** Writes until the disk is full: the next page SQLite needs is not there. */
    private static void fill(Path file) throws IOException {
        byte[] block = new byte[64 * 1024];
        try (OutputStream out = Files.newOutputStream(file)) {
            while (true) {
                out.write(block);
            }
        } catch (IOException full) {
            // ENOSPC: what a full disk says
        }
    }

    @Test
    void onAFullDiskNoRequestIsTakenTheBrakeWorksAndHealthSaysSo() throws Exception {
        Path disk = smallDisk();
        Path data = disk.resolve("data");
        try (TestServer server = new TestServer(data, "--speed", "20")) {
            String nurse = server.addAndLogin(server.manager(), "n01", "nurse-secret-1");
            fill(disk.resolve("filler"));

            for (int i = 0; i < 3; i++) {
                TestServer.Reply r = server.post("/api/requests", nurse, REQUEST);
                assertEquals(503, r.status(), r.raw());
                String said = r.body().get("error").asText();
                assertTrue(said.startsWith("the server's data folder could not be written (the disk is full), so the"
                        + " request was not taken and nothing was planned"), said);
                assertFalse(said.contains("SQLITE") || said.contains(data.toString()), said);
            }
            assertEquals("[]", server.get("/api/plan", nurse).body().get("order").toString(), "nothing planned");
            assertFalse(server.get("/api/robot", nurse).body().has("serving"));

            TestServer.Reply health = server.get("/api/health", null);
            assertEquals(503, health.status(), health.raw());
            assertEquals("the server's data folder could not be written (the disk is full): no request is taken until"
                    + " it takes writes again; the brake still works", health.body().get("error").asText());

            TestServer.Reply brake = server.post("/api/robot/brake", nurse, null);
            assertEquals(200, brake.status(), brake.raw());
            assertTrue(brake.body().get("done").asBoolean());
            assertEquals("BRAKED", brake.body().get("state").asText());
            assertTrue(brake.body().get("message").asText().startsWith("braked; the audit log could not record it"),
                    brake.raw());

            TestServer.Reply login = server.post("/api/login", null, "{\"user\":\"n01\",\"secret\":\"nurse-secret-1\"}");
            assertEquals(503, login.status(), login.raw());
            assertTrue(login.body().get("error").asText().startsWith("the server's data folder could not be written"
                    + " (the disk is full)"), login.raw());

            Files.delete(disk.resolve("filler"));
            TestServer.Reply again = server.post("/api/requests", nurse, REQUEST);
            assertEquals(201, again.status(), again.raw());
            assertEquals(200, server.get("/api/health", null).status(), "the store takes writes again");
            assertEquals(1, server.get("/api/requests", nurse).body().size(), "only the committed request exists");
        } finally {
            unmount(disk);
        }
    }

    @Test
    void aSecondServerIsRefusedEvenWhenKbhLockWasDeleted() throws Exception {
        Path data = Files.createTempDirectory("kbh-second-server");
        try (TestServer first = new TestServer(data)) {
            Files.delete(data.resolve("kbh.lock"));
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            int code = new CommandLine(new ServeCommand(new PrintStream(out, true, StandardCharsets.UTF_8)))
                    .execute("--data", data.toString(), "--port", "0");
            String said = out.toString(StandardCharsets.UTF_8);
            assertEquals(2, code, said);
            assertTrue(said.contains("another kbh serve (process " + ProcessHandle.current().pid() + ") serves the"
                    + " database"), said);
            assertEquals(200, first.get("/api/health", null).status(), "the first one serves on");
        }
    }
}
