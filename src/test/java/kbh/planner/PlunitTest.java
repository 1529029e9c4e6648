package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.TimeUnit;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;

/** Runs the plunit tests that sit beside every policy module, in the real swipl. */
class PlunitTest {
    @Test
    void everyPolicyModulePassesItsPlunitTests() throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder("swipl", "src/main/prolog/run_tests.pl")
                .directory(KbhHome.get().toFile()).redirectErrorStream(true);
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        p.waitFor(120, TimeUnit.SECONDS);
        System.out.println(out);
        assertEquals(0, p.exitValue(), "plunit failed:\n" + out);
    }
}
