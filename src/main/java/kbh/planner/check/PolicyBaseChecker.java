package kbh.planner.check;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import kbh.planner.PolicyContract;
import kbh.planner.PolicyLoadException;
import kbh.planner.PrologUnavailableException;
import kbh.planner.SettingFolder;
import kbh.util.KbhHome;

/**
 * Runs {@code kbh_check.pl} on one Policy-Base folder in a {@code swipl} process of its own: folders share module
 * names, so one process holds one folder; and the checks run the folder's rules, which must not touch the KB
 * Planner's engine.
 */
public final class PolicyBaseChecker {
    /** The default limit on each exported goal the check asks: a plan's goals take milliseconds. */
    public static final Duration DEFAULT_LIMIT = Duration.ofSeconds(2);

    /** A looping rule that deepens the stack fills this in a moment, not the default 1 GB in seconds. */
    private static final String STACK_LIMIT = "--stack-limit=128m";

    private PolicyBaseChecker() {
    }

    /**
     * Also the doctor's one line per folder ({@link #doctorLine}).
     *
     * @param folder a Policy-Base folder
     * @param limit how long each exported goal may run before it counts as a loop
     * @return the findings
     * @throws IllegalArgumentException when the folder does not exist
     * @throws PrologUnavailableException when swipl cannot be started
     */
    public static CheckReport check(Path folder, Duration limit) throws InterruptedException {
        Path abs = folder.toAbsolutePath().normalize();
        if (!Files.isDirectory(abs)) {
            throw new IllegalArgumentException("policy folder not found: " + abs);
        }
        List<Finding> findings = new ArrayList<>();
        List<String> required = List.of();
        String contract = "none";
        try {
            required = PolicyContract.forFolder(abs);
            contract = required.isEmpty() ? "none" : required == PolicyContract.OFFICE
                    ? SettingFolder.Contract.OBJECTS.word() : SettingFolder.Contract.REQUESTS.word();
            if (required.isEmpty()) {
                findings.add(new Finding(null, 0, Finding.Severity.ERROR, "holds neither an office Policy-Base"
                        + " (plan_obj_delivery.P) nor a hospital one (sorted_service_request.P), and no " + SettingFolder.FILE));
            } else {
                required = new ArrayList<>(required);
                required.addAll(PolicyContract.SETTING);
            }
        } catch (PolicyLoadException e) {
            findings.add(new Finding(abs.resolve(SettingFolder.FILE), 0, Finding.Severity.ERROR, e.getMessage()));
        }
        List<String> out = run(abs, contract, required, limit);
        int modules = -1;
        List<String> missing = new ArrayList<>();
        for (String line : out) {
            if (line.startsWith("missing: ")) {
                missing.add(line.substring("missing: ".length()));
            } else if (line.startsWith("checked: ")) {
                modules = Integer.parseInt(line.substring("checked: ".length()).strip());
            } else {
                Finding.parse(line).ifPresent(findings::add);
            }
        }
        if (modules < 0) {
            // kbh_check.pl stopped before its last line: say what it printed, not a Java exception.
            findings.add(new Finding(null, 0, Finding.Severity.ERROR, "the check stopped before its end: "
                    + (out.isEmpty() ? "swipl printed nothing" : out.get(out.size() - 1))));
            modules = 0;
        }
        if (!missing.isEmpty()) {
            findings.add(new Finding(null, 0, Finding.Severity.ERROR, "lacks " + PolicyContract.describe(missing)
                    + ", which KBH calls (planning contract " + contract + "; is it the right folder?)"));
        }
        // In file and line order, what is about the folder as a whole last: a missing contract predicate is often
        // the consequence of a finding in a file (a module's export without clauses, a syntax error).
        findings.sort(Comparator.comparing((Finding f) -> f.file() == null)
                .thenComparing(f -> f.file() == null ? "" : f.file().toString())
                .thenComparingInt(Finding::line));
        return new CheckReport(abs, modules, List.copyOf(findings));
    }

    /**
     * {@code kbh doctor}'s Policy-Base line: the same checks as {@code kbh check}.
     *
     * @return "N modules load without errors from DIR", with the count of warnings
     * @throws IllegalStateException naming the first error (and how many more)
     */
    public static String doctorLine(Path folder) throws InterruptedException {
        CheckReport r = check(folder, DEFAULT_LIMIT);
        String more = "kbh check --kb " + Finding.shown(folder) + " lists them";
        if (r.errors() > 0) {
            Finding first = r.findings().stream().filter(f -> f.severity() == Finding.Severity.ERROR).findFirst()
                    .orElseThrow();
            throw new IllegalStateException(first.format(folder)
                    + (r.errors() > 1 ? " (and " + (r.errors() - 1) + " more errors: " + more + ")" : ""));
        }
        return r.modules() + " modules load without errors from " + r.folder()
                + (r.warnings() > 0 ? ", " + CheckReport.plural(r.warnings(), "warning") + " (" + more + ")" : "");
    }

    private static List<String> run(Path dir, String contract, List<String> required, Duration limit)
            throws InterruptedException {
        Path checker = KbhHome.get().resolve("src/main/prolog/kbh_check.pl");
        String seconds = String.format(Locale.ROOT, "%.3f", limit.toMillis() / 1000.0);
        String goal = "use_module('" + quote(checker.toString()) + "'), kbh_check_print('" + quote(dir.toString())
                + "', " + contract + ", [" + String.join(",", required) + "], " + seconds + ")";
        Process p;
        try {
            p = new ProcessBuilder("swipl", STACK_LIMIT, "-q", "-g", goal, "-t", "halt")
                    .redirectErrorStream(true)
                    .redirectInput(ProcessBuilder.Redirect.from(new File("/dev/null"))) // a rule that reads gets end of file
                    .start();
        } catch (IOException e) {
            throw new PrologUnavailableException("swipl cannot be started (" + e.getMessage()
                    + "): apt-get install swi-prolog-nox", e);
        }
        try {
            String text = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            if (!p.waitFor(10, TimeUnit.MINUTES)) {
                p.destroyForcibly();
            }
            return text.lines().filter(l -> !l.isBlank()).toList();
        } catch (IOException e) {
            p.destroyForcibly();
            return List.of("reading swipl's output failed: " + e.getMessage());
        }
    }

    private static String quote(String s) {
        return s.replace("\\", "\\\\").replace("'", "\\'");
    }
}
