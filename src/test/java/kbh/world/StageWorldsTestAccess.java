package kbh.world;

import java.io.IOException;
import java.nio.file.Path;

/** Lets tests of other packages reuse the Stage test-data fixtures. */
public final class StageWorldsTestAccess {
    private StageWorldsTestAccess() {
    }

    public static Path stage() {
        return StageWorldsTest.stage();
    }

    public static Path hospitalSectionWorld(Path dir) throws IOException {
        return StageWorldsTest.hospitalSectionWorld(dir);
    }
}
