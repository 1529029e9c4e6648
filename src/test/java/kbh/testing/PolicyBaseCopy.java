package kbh.testing;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import kbh.util.KbhHome;

/** Copies a bundled Policy-Base into a test's folder, as a knowledge-base administrator would start. */
public final class PolicyBaseCopy {
    private PolicyBaseCopy() {
    }

    /** @return the copy of the bundled "office" or "hospital" Policy-Base, as {@code dir/scenario} */
    public static Path of(String scenario, Path dir) throws IOException {
        return without(scenario, dir, Set.of());
    }

    /**
     * Edits one module of a copy as a KBA would: every {@code from} becomes {@code to}.
     *
     * @throws AssertionError when the module does not hold {@code from} (the test would prove nothing)
     */
    public static void edit(Path kb, String module, String from, String to) throws IOException {
        Path file = kb.resolve(module);
        String text = Files.readString(file);
        if (!text.contains(from)) {
            throw new AssertionError(module + " of the copy holds no '" + from + "'");
        }
        Files.writeString(file, text.replace(from, to));
    }

    /** @return a copy that leaves out the named module files (e.g. "explain_plan.P") */
    public static Path without(String scenario, Path dir, Set<String> leftOut) throws IOException {
        Path kb = dir.resolve(scenario);
        Files.createDirectories(kb);
        // Every module of the Policy-Base, an overlay's bases' too: the copy stands on its own.
        for (Path f : kbh.planner.PolicyFiles.modules(KbhHome.policyBase(scenario))) {
            if (!leftOut.contains(f.getFileName().toString())) {
                Files.copy(f, kb.resolve(f.getFileName()));
            }
        }
        return kb;
    }
}
