package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import kbh.testing.PolicyBaseCopy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** public_event/1 names kinds of the timeline's events, or the access policy does not load. */
class PublicEventKindsTest {
    @Test
    void aMisspeltKindIsALoadErrorNamingItsClause(@TempDir Path dir) throws Exception {
        Path kb = PolicyBaseCopy.of("hospital", dir);
        PolicyBaseCopy.edit(kb, "access_policy.P", "public_event(braked).", "public_event(brakd).");
        Path file = kb.resolve("access_policy.P");
        int line = Files.readAllLines(file).indexOf("public_event(brakd).") + 1;
        PolicyLoadException e = assertThrows(PolicyLoadException.class,
                () -> new AccessPolicy(new KBPlanner(kb, KBPlanner.DEFAULT_TIME_LIMIT)));
        assertTrue(e.getMessage().startsWith(file + ":" + line + ": public_event(brakd) names no kind of the"
                + " timeline's events; the kinds are activated, start, "), e.getMessage());
    }
}
