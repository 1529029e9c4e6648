package kbh.door;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import kbh.cli.ConsoleCommand;
import picocli.CommandLine;

/** The front-ends a person types at, run in-process: the console (local or --connect), and an HTTP refusal. */
final class FrontEnds {
    private FrontEnds() {
    }

    /** @return what {@code kbh console ARGS} printed for a typed script */
    static String console(String script, String... args) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        ConsoleCommand c = new ConsoleCommand(new ByteArrayInputStream(script.getBytes(StandardCharsets.UTF_8)),
                new PrintStream(bytes, true, StandardCharsets.UTF_8));
        new CommandLine(c).execute(args);
        return bytes.toString(StandardCharsets.UTF_8);
    }

    /** @return the sentence of an HTTP refusal, after checking its status */
    static String refused(kbh.server.TestServer.Reply r, int status) {
        org.junit.jupiter.api.Assertions.assertEquals(status, r.status(), r.raw());
        return r.body().get("error").asText();
    }

}
