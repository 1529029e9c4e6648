package kbh.cli;

import java.io.PrintWriter;
import java.util.List;
import kbh.planner.PolicyLoadException;
import kbh.planner.PrologEngine;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.ScopeType;

/** The {@code kbh} command line: one entry point for every way a user meets the robot. */
@Command(name = "kbh", mixinStandardHelpOptions = true, versionProvider = Kbh.Version.class,
        description = "KBH: a knowledge-based control system for human-centred service robots.")
public final class Kbh {
    /** The subcommands, in the order help lists them. */
    private static final java.util.List<Class<?>> SUBCOMMANDS = java.util.List.of(PlanCommand.class,
            DiffCommand.class, DiffPlannerCommand.class, ScenarioCommand.class, ConsoleCommand.class,
            ServeCommand.class, UsersCommand.class, MemoryCommand.class, GotoCommand.class, WorldCommand.class,
            BenchCommand.class, CheckCommand.class, DoctorCommand.class,
            CommandLine.HelpCommand.class);

    /**
     * The one-shot commands that always ask the Policy-Base: SWI-Prolog starts on its own thread while picocli
     * parses their command line (a user waits for these; a server or a console starts once).
     */
    private static final java.util.Set<String> STARTS_PROLOG_EARLY = java.util.Set.of("plan", "scenario", "check",
            "diff");

    @Option(names = "--debug", scope = ScopeType.INHERIT, description = "Print stack traces of errors.")
    boolean debug;

    /** @param args the command line */
    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        if (java.util.Arrays.asList(args).contains("--debug")) {
            // Before the first logger exists: the threads' logs then carry their stack traces.
            System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "debug");
            System.setProperty("org.slf4j.simpleLogger.log.io.javalin", "info");
            System.setProperty("org.slf4j.simpleLogger.log.org.eclipse.jetty", "info");
        }
        if (args.length > 0 && STARTS_PROLOG_EARLY.contains(args[0])
                && java.util.Collections.disjoint(java.util.Arrays.asList(args), List.of("-h", "--help", "-V", "--version"))) {
            PrologEngine.startEarly();
        }
        int code;
        try {
            code = commandLine(args.length > 0 ? args[0] : null).execute(args);
        } catch (LinkageError e) {
            // picocli passes Errors through; a missing jpl.jar shows up here as NoClassDefFoundError.
            System.err.println("kbh: SWI-Prolog's Java interface (JPL) is missing (" + e.getMessage()
                    + "). Install it: apt-get install swi-prolog-nox swi-prolog-java (or run ./kbh, which does)");
            code = ExceptionExitCodes.INSTANCE.getExitCode(e);
        }
        System.exit(code);
    }

    /** @return the configured command line with every subcommand, with KBH's error handling (used by tests too) */
    public static CommandLine commandLine() {
        return commandLine(null);
    }

    /**
     * @param first the first argument: when it names a subcommand, only that one is built
     * @return the configured command line
     */
    static CommandLine commandLine(String first) {
        // picocli builds each command's model by reflection when it is added: all twelve cost about 0.4 s of
        // every start (measured with -Xlog:class+load:uptime), so a run builds only the one it runs. Help, a
        // typo (picocli's suggestions) and no subcommand at all still get the full tree.
        boolean one = first != null && SUBCOMMANDS.stream().anyMatch(c -> !c.equals(CommandLine.HelpCommand.class)
                && nameOf(c).equals(first));
        CommandLine cl = new CommandLine(new Kbh());
        for (Class<?> c : SUBCOMMANDS) {
            if (!one || nameOf(c).equals(first)) {
                cl.addSubcommand(c);
            }
        }
        cl.setExecutionExceptionHandler(Kbh::handle);
        cl.setParameterExceptionHandler(Kbh::badUsage);
        cl.setExitCodeExceptionMapper(ExceptionExitCodes.INSTANCE);
        return cl;
    }

    /**
     * A mistyped command line gets the line that names the mistake, picocli's "did you mean", and where the
     * usage is: not the whole usage, which buried the one line that mattered (25 lines for "kbh console office").
     */
    private static int badUsage(CommandLine.ParameterException e, String[] args) {
        CommandLine cl = e.getCommandLine();
        PrintWriter err = cl.getErr();
        err.println("kbh: " + kbh.util.Printable.of(e.getMessage()) + hint(e, cl)
                + "; see '" + cl.getCommandSpec().qualifiedName() + " --help' for how to use it");
        err.flush();
        return cl.getCommandSpec().exitCodeOnInvalidInput();
    }

    /**
     * @return " (did you mean ...?)": an option whose value the stray word is ("kbh console office": --world
     *     office), else picocli's nearest options or commands; "" when there is none
     */
    private static String hint(CommandLine.ParameterException e, CommandLine cl) {
        if (!(e instanceof CommandLine.UnmatchedArgumentException u)) {
            return "";
        }
        List<String> guesses = new java.util.ArrayList<>();
        for (String word : u.getUnmatched()) {
            for (CommandLine.Model.OptionSpec o : cl.getCommandSpec().options()) {
                List<String> labels = java.util.Arrays.asList(o.paramLabel().split("\\|"));
                // SETTING stands for the bundled settings' names (kbh_setting.P's folders).
                if (labels.contains(word) || labels.contains("SETTING")
                        && kbh.planner.SettingFolder.bundledNames().contains(word)) {
                    guesses.add(o.longestName() + " " + word);
                }
            }
        }
        if (guesses.isEmpty()) {
            guesses.addAll(u.getSuggestions());
        }
        return guesses.isEmpty() ? "" : " (did you mean " + String.join(" or ", guesses.stream().limit(3).toList()) + "?)";
    }

    /** Turns an exception into one line naming the problem; the exit code is the mapper's (README, "Exit codes"). */
    private static int handle(Exception e, CommandLine cl, CommandLine.ParseResult parsed) {
        PrintWriter err = cl.getErr();
        Kbh root = cl.getCommandSpec().root().userObject() instanceof Kbh k ? k : null;
        err.println("kbh: " + kbh.util.Failures.describe(e)); // printable: file text may carry terminal escapes
        if (e instanceof PolicyLoadException ple && ple.errors().size() > 1) {
            ple.errors().stream().limit(10).forEach(line -> err.println("  " + kbh.util.Printable.of(line)));
        }
        if (root != null && root.debug) {
            e.printStackTrace(err);
        } else if (!(e instanceof IllegalArgumentException)
                && (!(e instanceof RuntimeException) || e.getClass().getPackageName().startsWith("java."))) {
            // An unexpected failure, not a person's bad input: the trace helps whoever reports it.
            err.println("kbh: run with --debug for the stack trace");
        }
        err.flush();
        return cl.getExitCodeExceptionMapper().getExitCode(e);
    }

    private static String nameOf(Class<?> command) {
        return command.getAnnotation(Command.class).name();
    }

    /** Reports the version from the jar's manifest. */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            String v = Kbh.class.getPackage().getImplementationVersion();
            return new String[] {"kbh " + (v == null ? "(development build)" : v)};
        }
    }
}
