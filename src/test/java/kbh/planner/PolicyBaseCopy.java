package kbh.planner;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.cli.KbhHome;

/** Copies a bundled Policy-Base into a test's folder, as a knowledge-base administrator would start. */
final class PolicyBaseCopy {
    private PolicyBaseCopy() {
    }

    static Path of(String scenario, Path dir) throws IOException {
        Path kb = dir.resolve(scenario);
        Files.createDirectories(kb);
        try (var files = Files.list(KbhHome.policyBase(scenario))) {
            for (Path f : files.filter(f -> f.toString().endsWith(".P")).toList()) {
                Files.copy(f, kb.resolve(f.getFileName()));
            }
        }
        return kb;
    }
}
