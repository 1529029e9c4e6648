package kbh.planner.check;

import java.nio.file.Path;
import java.util.List;

/**
 * What {@code kbh check} found in one Policy-Base folder.
 *
 * @param folder the folder checked
 * @param modules how many module files it has (an overlay's own and its base's)
 * @param findings in file and line order, the findings without a file last
 */
public record CheckReport(Path folder, int modules, List<Finding> findings) {
    /** @return the number of errors */
    public long errors() {
        return findings.stream().filter(f -> f.severity() == Finding.Severity.ERROR).count();
    }

    /** @return the number of warnings */
    public long warnings() {
        return findings.size() - errors();
    }

    /** @return "2 errors, 1 warning" */
    public String counts() {
        return counts(errors(), warnings());
    }

    /** @return "2 errors, 1 warning" */
    public static String counts(long errors, long warnings) {
        return plural(errors, "error") + ", " + plural(warnings, "warning");
    }

    static String plural(long n, String word) {
        return n + " " + word + (n == 1 ? "" : "s");
    }
}
