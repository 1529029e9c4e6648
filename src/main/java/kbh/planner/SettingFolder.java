package kbh.planner;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import kbh.util.KbhHome;
import org.jpl7.Term;

/**
 * A setting is a folder: a Policy-Base folder says in its {@code kbh_setting.P} what the setting is called, how
 * the panels name the place, which world the robot runs in and which planning contract its modules follow. KBH
 * reads these facts before it loads the folder, and chooses by them alone: no command, front-end or class of KBH
 * names a setting (a third one is a folder, not Java).
 *
 * @param dir the Policy-Base folder
 * @param name e.g. "hospital": what kbh scenario NAME, --world NAME and a scenario's "scenario NAME" line say
 * @param title e.g. "the hospital", as the HRI panels name the place
 * @param world the world's file name under the project's worlds/ folder
 * @param contract which modules KBH asks to plan
 */
public record SettingFolder(Path dir, String name, String title, String world, Contract contract) {
    /** The planning contracts KBH knows: the Java mechanism a folder's modules plug into. */
    public enum Contract {
        /** People's requests from one place to another, re-planned at every task boundary (the hospital's modules). */
        REQUESTS,
        /** Objects from a desk for receivers, delivered in rounds (the office's modules). */
        OBJECTS;

        /** @return "requests" or "objects", as kbh_setting.P says it */
        public String word() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /** The setting a command runs when it is given none: the thesis's hospital scenario (section 5.3.4). */
    public static final String DEFAULT = "hospital";

    /** The file every setting folder has. */
    public static final String FILE = "kbh_setting.P";

    /** @return the world file of this setting, in the project's worlds/ folder */
    public Path worldFile() {
        return KbhHome.worlds().resolve(world);
    }

    /**
     * Reads a folder's kbh_setting.P. A folder without one (written before settings were folders) is judged by
     * its modules, named after itself, and runs in no world of its own.
     *
     * @throws PolicyLoadException naming the file and what it lacks (exit 2)
     */
    public static SettingFolder read(Path dir) {
        Path file = PolicyFiles.file(dir, FILE); // an overlay's own, else its base's
        if (file == null) {
            List<String> modules = PolicyContract.byFiles(dir);
            if (modules.isEmpty()) {
                throw new PolicyLoadException("the Policy-Base folder " + dir + " has no " + FILE + " (which says the"
                        + " setting's name, world and planning contract) and none of the modules of a known contract",
                        List.of());
            }
            Contract c = modules == PolicyContract.OFFICE ? Contract.OBJECTS : Contract.REQUESTS;
            String name = dir.getFileName() == null ? "setting" : dir.getFileName().toString();
            return new SettingFolder(dir, name, name, null, c);
        }
        Map<String, String> facts = new LinkedHashMap<>();
        try {
            for (Term t : KBPlanner.readFactsFile(file)) {
                if (t.isCompound() && t.arity() == 1) {
                    facts.putIfAbsent(t.name(), Terms.text(t.arg(1)));
                }
            }
        } catch (FactsFileException e) {
            throw new PolicyLoadException(e.getMessage(), List.of(e.getMessage()));
        }
        List<String> missing = new ArrayList<>();
        for (String f : List.of("setting", "setting_title", "setting_world", "planning_contract")) {
            if (!facts.containsKey(f)) {
                missing.add(f + "/1");
            }
        }
        if (!missing.isEmpty()) {
            throw new PolicyLoadException(file + " has no fact " + String.join(", ", missing), List.of());
        }
        String contract = facts.get("planning_contract");
        Contract c = Stream.of(Contract.values()).filter(x -> x.word().equals(contract)).findFirst()
                .orElseThrow(() -> new PolicyLoadException(file + ": planning_contract(" + contract + ") is none of"
                        + " requests, objects", List.of()));
        return new SettingFolder(dir, facts.get("setting"), facts.get("setting_title"), facts.get("setting_world"), c);
    }

    /** @return the bundled settings: the folders of src/main/prolog/ that have a kbh_setting.P, by name */
    public static List<Path> bundledFolders() {
        Path root = KbhHome.get().resolve("src/main/prolog");
        try (Stream<Path> s = Files.list(root)) {
            return s.filter(d -> Files.isRegularFile(d.resolve(FILE))).sorted().toList();
        } catch (IOException e) {
            return List.of();
        }
    }

    /** What a setting's name is: a Prolog atom without quotes, and its folder's name. */
    public static final String NAME = "[a-z][A-Za-z0-9_]{0,63}";

    /** The bundled settings' names, read once: the folders do not change while KBH runs. */
    private static volatile List<String> bundledNames;

    /**
     * @return the names of the bundled settings, e.g. [hospital, office]: the folders of src/main/prolog/ with a
     *     kbh_setting.P whose names are setting names (hospital-scalable/ is another Policy-Base of the hospital,
     *     for --kb); {@link #bundled} checks that the folder's setting/1 says its name
     */
    public static List<String> bundledNames() {
        List<String> names = bundledNames;
        if (names == null) {
            List<String> found = new ArrayList<>();
            for (Path d : bundledFolders()) {
                String dirName = d.getFileName().toString();
                // A folder named as a setting may be (letters, digits, _): listed even when its kbh_setting.P
                // says another name or cannot be read, so that bundled(name) says what is wrong with it.
                if (dirName.matches(NAME)) {
                    found.add(dirName);
                }
            }
            names = List.copyOf(found);
            bundledNames = names;
        }
        return names;
    }

    /**
     * @param name a bundled setting's name, any case
     * @return its folder, or null when no bundled folder has that name
     */
    public static SettingFolder bundled(String name) {
        if (name == null || !bundledNames().contains(name.toLowerCase(Locale.ROOT))) {
            return null;
        }
        SettingFolder f = read(KbhHome.policyBase(name.toLowerCase(Locale.ROOT)));
        if (!f.name().equals(name.toLowerCase(Locale.ROOT))) {
            throw new PolicyLoadException(f.dir().resolve(FILE) + " says setting(" + f.name() + "); a bundled setting's"
                    + " folder is named after it: rename the folder or the setting", List.of());
        }
        return f;
    }
}
