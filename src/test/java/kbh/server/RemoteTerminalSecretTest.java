package kbh.server;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import kbh.hri.TmuxTerminal;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The HRI panel of a server on a real terminal (tmux): the secret asked after {@code login} is masked and
 * never shown, and the line typed right after it is a command again, not a second secret.
 */
class RemoteTerminalSecretTest {
    @TempDir
    Path dir;

    @Test
    void theSecretIsMaskedAndTheNextLineIsACommand() throws Exception {
        try (TestServer server = new TestServer(Files.createTempDirectory("kbh-remote-secret"), "--speed", "20")) {
            server.addAndLogin(server.manager(), "n01", "nurse-secret-1");
            List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                    .toString(), "-Duser.home=" + dir, "-cp", System.getProperty("java.class.path"),
                    "-Dkbh.home=" + System.getProperty("kbh.home", "."), "kbh.cli.Kbh", "console", "--connect",
                    "http://127.0.0.1:" + server.port));
            try (TmuxTerminal t = TmuxTerminal.start(dir, 140, 45, cmd)) {
                t.awaitText("Type help for the commands", 60);
                t.typeLine("login n01");
                t.awaitText("secret for n01:", 30); // rows() trims the space after the colon
                t.typeLine("nurse-secret-1");
                t.typeLine("people"); // typed at once: it must be read as a command
                String screen = t.awaitText("logged in as n01", 30);
                screen = t.awaitText("the people list", s -> s.contains("kbh> people") && s.contains("d01"), 30);
                assertTrue(screen.contains("secret for n01: **************"), screen);
                assertFalse(screen.contains("nurse-secret-1"), "the secret is on the screen:\n" + screen);
                t.typeLine("quit");
                t.awaitText("EXIT=", 30);
            }
        }
    }
}
