package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.testing.PolicyBaseCopy;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A KBA's overlay (src/main/prolog/README.md, "Write an overlay"): a folder that names the hospital as its base
 * and holds one changed module plans with that module everywhere it is imported, the base's other modules
 * unchanged; a base that is no folder is refused naming the file and line. One Policy-Base per JVM: this class
 * loads only its overlay.
 */
class OverlayFolderTest {
    @TempDir
    Path tmp;

    /** Nurses ranked below every patient, in an overlay that holds only user_priority_policy.P. */
    private Path nursesLast() throws IOException {
        Path overlay = tmp.resolve("nurses-last");
        Files.createDirectories(overlay);
        Files.writeString(overlay.resolve("kbh_folder.P"), "% the hospital, nurses last\nbase('"
                + KbhHome.policyBase("hospital").toString().replace("'", "\\'") + "').\n");
        Files.copy(KbhHome.policyBase("hospital").resolve("user_priority_policy.P"),
                overlay.resolve("user_priority_policy.P"));
        PolicyBaseCopy.edit(overlay, "user_priority_policy.P", "user_rank(UID, 201)", "user_rank(UID, 401)");
        return overlay;
    }

    @Test
    void theOverlaysModuleDecidesTheOrderAndTheBaseGivesTheRest() throws IOException {
        // The hospital's own sample plan is [4,1,3]: nurse n01's request 4 first (README, kbh plan).
        CliRunner r = CliRunner.run("plan", "--kb", nursesLast().toString());
        assertEquals(1, r.code(), "a refused request makes plan exit 1, as on the hospital itself: " + r.err());
        assertTrue(r.out().contains("Requests: [1,3,4]"), r.out());
        // The refusal of request 2 is the base's service execution policy, unchanged.
        assertTrue(r.out().contains("Refused request 2: p02 (a patient) may not request deliverMedicine"), r.out());
    }

    @Test
    void aBaseThatIsNoFolderIsRefusedWithFileAndLine() throws IOException {
        Path overlay = tmp.resolve("typo");
        Files.createDirectories(overlay);
        Files.writeString(overlay.resolve("kbh_folder.P"), "% a typo in the base\nbase('../hospitl').\n");
        CliRunner r = CliRunner.run("plan", "--kb", overlay.toString());
        assertEquals(2, r.code(), r.out());
        assertTrue(r.err().contains(overlay.resolve("kbh_folder.P") + ":2: error: base('../hospitl') is no folder"),
                r.err());
        assertFalse(r.err().contains("Exception"), r.err());
    }
}
