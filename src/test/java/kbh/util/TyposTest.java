package kbh.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.List;
import org.junit.jupiter.api.Test;

class TyposTest {
    private static final List<String> IDS = List.of("d01", "n01", "p01", "p02", "kim", "ali");

    @Test
    void theNearestWithinTheDistanceOrNone() {
        assertEquals("femaleWard", Typos.closest("femalWard", List.of("maleWard", "femaleWard")));
        assertEquals("maleWard", Typos.closest("MALEWARD", List.of("maleWard", "femaleWard")), "case is ignored");
        assertNull(Typos.closest("kitchen", List.of("maleWard", "femaleWard")));
        assertNull(Typos.closest("x".repeat(Typos.MAX_TYPO_LENGTH + 1), List.of("x")), "a pasted page is no typo");
    }

    @Test
    void everyNameAsNearIsGivenAndNoneBeyondTheDistance() {
        assertEquals(List.of("p01", "p02"), Typos.nearest("p0x", IDS, 1));
        assertEquals(List.of("kim"), Typos.nearest("kin", IDS, 1));
        assertEquals(List.of(), Typos.nearest("kmi", IDS, 1), "two edits from kim: beyond one");
        assertEquals(List.of("kim", "ali"), Typos.nearest("kmi", IDS, 2), "both two edits away");
    }
}
