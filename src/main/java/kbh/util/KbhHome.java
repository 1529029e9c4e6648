package kbh.util;

import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Finds the KBH installation folder, the one holding {@code worlds/} and
 * {@code src/main/prolog/}, so that the bundled worlds and policies are found
 * whether KBH runs from {@code target/kbh.jar}, from Maven, or from elsewhere.
 */
public final class KbhHome {
    private KbhHome() {
    }

    /** @return the home folder: {@code -Dkbh.home}, {@code $KBH_HOME}, the jar's project, or the working folder */
    public static Path get() {
        String prop = System.getProperty("kbh.home");
        if (prop != null && !prop.isBlank()) {
            return Path.of(prop).toAbsolutePath().normalize();
        }
        String env = System.getenv("KBH_HOME");
        if (env != null && !env.isBlank()) {
            return Path.of(env).toAbsolutePath().normalize();
        }
        Path fromJar = besideJar();
        if (fromJar != null) {
            return fromJar;
        }
        return Path.of("").toAbsolutePath();
    }

    /** @return the bundled worlds folder */
    public static Path worlds() {
        return get().resolve("worlds");
    }

    /** @return the bundled Policy-Base folder of one setting, by its name (a folder of src/main/prolog/) */
    public static Path policyBase(String scenario) {
        return get().resolve("src/main/prolog").resolve(scenario);
    }

    private static Path besideJar() {
        try {
            Path code = Path.of(KbhHome.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            // target/kbh.jar or target/classes: the project is two levels up.
            for (Path p = code.getParent(); p != null; p = p.getParent()) {
                if (Files.isDirectory(p.resolve("worlds")) && Files.isDirectory(p.resolve("src/main/prolog"))) {
                    return p;
                }
            }
        } catch (URISyntaxException | SecurityException | NullPointerException e) {
            return null;
        }
        return null;
    }
}
