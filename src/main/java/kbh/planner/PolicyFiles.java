package kbh.planner;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import kbh.util.KbhHome;
import org.jpl7.Atom;
import org.jpl7.PrologException;
import org.jpl7.Query;
import org.jpl7.Term;

/**
 * The files of a Policy-Base folder as the loader sees them: a folder may be an overlay (its kbh_folder.P names
 * the folder it builds on) that holds only the modules it adds or replaces, so a module's file is the nearest
 * folder's of the chain. The rule is the loader's ({@code kbh_loader:kbh_policy_file/3}); Java asks it, so the
 * files KBH reads before loading are the ones it then loads.
 */
public final class PolicyFiles {
    /** The file that makes a folder an overlay: {@code base('../hospital').} */
    public static final String OVERLAY_FILE = "kbh_folder.P";

    private PolicyFiles() {
    }

    /**
     * @param name a file name, e.g. "kbh_setting.P"
     * @return the file of that name in the Policy-Base of the folder (its own, else its bases'), or null for none
     * @throws PolicyLoadException naming the kbh_folder.P line that is wrong
     */
    public static Path file(Path dir, String name) {
        if (!Files.isRegularFile(dir.resolve(OVERLAY_FILE))) {
            Path own = dir.resolve(name);
            return Files.isRegularFile(own) ? own : null; // no chain to follow: no Prolog needed
        }
        return PrologEngine.get().call(() -> {
            loadLoader();
            try {
                Map<String, Term> r = new Query("kbh_loader:kbh_policy_file(?, ?, F)", new Term[] {
                    new Atom(dir.toAbsolutePath().normalize().toString()), new Atom(name)}).oneSolution();
                return r == null ? null : Path.of(r.get("F").name());
            } catch (PrologException e) {
                throw new PolicyLoadException(faultOf(e), List.of(faultOf(e)));
            }
        });
    }

    /**
     * @return the .P modules of the folder's Policy-Base, sorted by name: its own and, for an overlay, each of its
     *     bases' that no nearer folder replaces
     * @throws PolicyLoadException naming the kbh_folder.P line that is wrong
     */
    public static List<Path> modules(Path dir) {
        return PrologEngine.get().call(() -> {
            loadLoader();
            try {
                Map<String, Term> r = new Query("kbh_loader:kbh_policy_files(?, Fs)", new Term[] {
                    new Atom(dir.toAbsolutePath().normalize().toString())}).oneSolution();
                return java.util.Arrays.stream(r.get("Fs").listToTermArray()).map(t -> Path.of(t.name())).toList();
            } catch (PrologException e) {
                throw new PolicyLoadException(faultOf(e), List.of(faultOf(e)));
            }
        });
    }

    /** @return whether the folder's Policy-Base has the file (its own or a base's) */
    public static boolean has(Path dir, String name) {
        return file(dir, name) != null;
    }

    private static void loadLoader() {
        Path loader = KbhHome.get().resolve("src/main/prolog/kbh_loader.pl");
        new Query("use_module(?)", new Term[] {new Atom(loader.toString())}).hasSolution();
    }

    /** The loader throws error(domain_error(policy_folder, Dir), context(_, Message)) for a faulty kbh_folder.P. */
    private static String faultOf(PrologException e) {
        Term t = e.term();
        if (t.isCompound() && t.arity() == 2 && t.arg(2).isCompound() && t.arg(2).arity() == 2) {
            Term message = t.arg(2).arg(2);
            if (message.isAtom()) { // JPL 7 gives strings as Atoms of type "string"
                return Terms.text(message);
            }
        }
        return "the folder's " + OVERLAY_FILE + " cannot be followed: " + t;
    }
}
