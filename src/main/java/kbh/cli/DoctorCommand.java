package kbh.cli;

import kbh.util.KbhHome;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;
import java.util.concurrent.Callable;
import kbh.planner.PrologDiagnostics;
import kbh.planner.PrologEngine;
import kbh.planner.check.PolicyBaseChecker;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code kbh doctor}: checks, one line each, that every part KBH needs is in place. */
@Command(name = "doctor", mixinStandardHelpOptions = true,
        description = "Check SWI-Prolog, JPL, native Prolog packages, the Policy-Bases and JBox2D.")
public final class DoctorCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--kb", paramLabel = "DIR",
            description = "Policy-Base folder to check (repeatable; default: every bundled setting).")
    List<Path> kbs = new ArrayList<>();

    private PrintWriter out;
    private int failures;

    @Override
    public Integer call() {
        out = spec.commandLine().getOut();
        failures = 0;
        String prolog = check("SWI-Prolog", () -> PrologEngine.get().version(),
                "apt-get install swi-prolog-nox swi-prolog-java");
        if (prolog != null) {
            check("JPL", PrologDiagnostics::jplVersions, "install jpl.jar and libjpl.so from the same SWI-Prolog "
                    + "(Debian: apt-get install --reinstall swi-prolog-java)");
            check("library(time)", PrologDiagnostics::timeLibrary,
                    "native SWI-Prolog packages do not load: reinstall swi-prolog-nox");
            List<Path> dirs = kbs.isEmpty()
                    ? kbh.planner.SettingFolder.bundledNames().stream().map(KbhHome::policyBase).toList() : kbs;
            for (Path dir : dirs) {
                check("Policy-Base " + dir.getFileName(), () -> PolicyBaseChecker.doctorLine(dir),
                        "fix the file and line named above, point --kb at a Policy-Base folder, or set KBH_HOME to the KBH project");
            }
        }
        check("JBox2D", DoctorCommand::jbox2dVersion, "rebuild with mvn package (JBox2D comes from Maven)");
        out.println(failures == 0 ? "All checks passed." : failures + " check(s) failed.");
        out.flush();
        return failures == 0 ? ExitCodes.OK : ExitCodes.ENVIRONMENT;
    }

    private interface Probe {
        String run() throws Exception;
    }

    private String check(String what, Probe probe, String fix) {
        try {
            String result = probe.run();
            out.printf("ok    %-22s %s%n", what, result);
            return result;
        } catch (Exception | LinkageError e) {
            failures++;
            out.printf("FAIL  %-22s %s%n      fix: %s%n", what, kbh.util.Failures.describe(e), fix);
            return null;
        }
    }

    static String jbox2dVersion() throws IOException {
        try (InputStream in = org.jbox2d.dynamics.World.class
                .getResourceAsStream("/META-INF/maven/org.jbox2d/jbox2d-library/pom.properties")) {
            Class.forName("org.jbox2d.dynamics.World");
            if (in == null) {
                return "present (version unknown)";
            }
            Properties p = new Properties();
            p.load(in);
            return "jbox2d-library " + p.getProperty("version");
        } catch (ClassNotFoundException e) {
            throw new IllegalStateException("JBox2D is not on the class path");
        }
    }
}
