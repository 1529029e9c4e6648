package kbh.sim;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.world.WorldModel;

/** Worlds the simulator's tests write as Stage world files and load. */
final class TestWorlds {
    private TestWorlds() {
    }

    /** @return the world of {@code body}, written to {@code t.world} in {@code dir} */
    static WorldModel load(Path dir, String body) throws IOException {
        Path w = dir.resolve("t.world");
        Files.writeString(w, body);
        return WorldModel.load(w);
    }
}
