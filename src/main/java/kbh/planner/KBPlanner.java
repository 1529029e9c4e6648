package kbh.planner;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import kbh.util.KbhHome;
import org.jpl7.Atom;
import org.jpl7.Compound;
import org.jpl7.PrologException;
import org.jpl7.Query;
import org.jpl7.Term;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The thesis's KB Planner: the only code in KBH that talks to the Policy-Base.
 *
 * <p>It loads one Policy-Base folder (XSB modules under SWI-Prolog's XSB
 * dialect), owns the dynamic EDB (it replaces facts as requests arrive and
 * complete) and answers queries under a time limit. The scenario-specific
 * Strategic/Executive planning lives in {@code OfficePlanner} and
 * {@code HospitalPlanner}, which ask their questions through this class.
 * Every call runs on the single Prolog thread of {@link PrologEngine}.
 */
public final class KBPlanner {
    /** The default limit for one planning query (issue 3: 2 s). */
    public static final Duration DEFAULT_TIME_LIMIT = Duration.ofSeconds(2);
    private static final Logger LOG = LoggerFactory.getLogger(KBPlanner.class);

    /** The Policy-Base this process has loaded; SWI-Prolog holds one set of modules per process. */
    private static Path loadedDir;

    private final PrologEngine engine;
    private final Path policyDir;
    private final Duration timeLimit;
    /** Goal texts parsed into terms, on the Prolog thread only (read and filled there). */
    private final Map<String, Term> parsedGoals = new java.util.HashMap<>();

    /**
     * Loads a Policy-Base folder, replacing any other one loaded before in this process.
     *
     * @param policyDir folder of {@code .P} modules
     * @param timeLimit limit for each query
     * @throws PolicyLoadException when the folder is missing or any module has an error
     */
    /** Goals asked and facts written, for tests and benchmarks that count the questions an answer costs. */
    private final java.util.concurrent.atomic.LongAdder goals = new java.util.concurrent.atomic.LongAdder();
    private final java.util.concurrent.atomic.LongAdder factsWritten = new java.util.concurrent.atomic.LongAdder();

    /** The longest time limit a query may have: a limit past it would let a looping policy hold the robot. */
    public static final Duration MAX_TIME_LIMIT = Duration.ofHours(1);

    /**
     * @param option how the person gave it ("--time-limit")
     * @return why a time limit in milliseconds cannot be one (not from 1 ms to an hour), or null
     */
    public static String timeLimitProblem(String option, long ms) {
        return ms >= 1 && ms <= MAX_TIME_LIMIT.toMillis() ? null
                : option + " must be from 1 to " + MAX_TIME_LIMIT.toMillis() + " ms (an hour), not " + ms;
    }

    public KBPlanner(Path policyDir, Duration timeLimit) {
        this.policyDir = policyDir.toAbsolutePath().normalize();
        this.timeLimit = timeLimit;
        String bad = timeLimitProblem("the planner's time limit", timeLimit.toMillis());
        if (bad != null) {
            throw new IllegalArgumentException(bad);
        }
        if (!Files.isDirectory(this.policyDir)) {
            throw new PolicyLoadException("policy folder not found: " + this.policyDir
                    + " (give --kb DIR with the .P modules of a Policy-Base)", List.of());
        }
        this.engine = PrologEngine.get();
        engine.call(this::load);
    }

    /** @return the loaded Policy-Base folder */
    public Path policyDir() {
        return policyDir;
    }

    /** @return the limit applied to every query */
    public Duration timeLimit() {
        return timeLimit;
    }

    /**
     * Loads KBH's own Prolog (the loader and the Java side's goals), the same for every Policy-Base; loaded once
     * (use_module of a loaded file is a no-op). Runs on the Prolog thread.
     *
     * @throws PolicyLoadException when a support file is missing
     */
    static void loadSupportFiles() {
        Path support = KbhHome.get().resolve("src/main/prolog");
        for (String f : List.of("kbh_java.pl", "kbh_loader.pl")) {
            Path p = support.resolve(f);
            if (!Files.isRegularFile(p)) {
                throw new PolicyLoadException("KBH's Prolog support file is missing: " + p
                        + " (run KBH from its project folder or set KBH_HOME)", List.of());
            }
            new Query("use_module(?)", new Term[] {new Atom(p.toString())}).hasSolution();
        }
    }

    private Void load() {
        loadSupportFiles();
        // A rule that writes (a KBA's write/1 while debugging) goes to standard error: KBH's
        // standard output is the command's answer, JSON under --json.
        new Query("set_stream(user_error, alias(user_output))").hasSolution();
        // The Policy-Base's own goals run under the same limit as a planning query.
        new Query("S is ? / 1000, kbh_loader:kbh_set_directive_time_limit(S)",
                new Term[] {new org.jpl7.Integer(timeLimit.toMillis())}).hasSolution();
        String loader = "kbh_loader:kbh_load_policy_dir(?, Errors)";
        synchronized (KBPlanner.class) {
            if (policyDir.equals(loadedDir)) {
                // Same folder again: start it afresh (EDB as in its files).
                loader = "kbh_java:kbh_reload_dir(?, Errors)";
            } else if (loadedDir != null) {
                // Both folders would define modules of the same names (object_facts, senior, ...),
                // and SWI-Prolog cannot swap a module's source file reliably in one process.
                throw new PolicyLoadException("this process already runs the Policy-Base in " + loadedDir
                        + "; KBH loads one Policy-Base per process (start another kbh for " + policyDir + ")",
                        List.of());
            }
        }
        Map<String, Term> r = new Query(loader, new Term[] {new Atom(policyDir.toString())}).oneSolution();
        synchronized (KBPlanner.class) {
            loadedDir = policyDir;
        }
        if (r == null) {
            throw new PolicyLoadException("the Policy-Base in " + policyDir + " did not load", List.of());
        }
        List<String> errors = new ArrayList<>();
        for (String raw : Terms.strings(r.get("Errors"))) {
            // SWI's syntax messages repeat the place the loader already put in front: say it once.
            String m = raw.replaceFirst("^(\\S+):(\\d+): (error|warning): \\1:\\2:(\\d+):", "$1:$2: $3: column $4:");
            if (isWarning(m)) {
                // A style warning (a singleton variable, say) must not stop the robot; the administrator sees it.
                LOG.warn("{}", m);
            } else {
                errors.add(m);
            }
        }
        if (!errors.isEmpty()) {
            throw new PolicyLoadException("the Policy-Base in " + policyDir + " has errors: " + errors.get(0)
                    + (errors.size() > 1 ? " (and " + (errors.size() - 1) + " more)" : ""), errors);
        }
        return null;
    }

    /**
     * Asks for the first solution of a goal, under the time limit.
     *
     * @param goal goal text with {@code ?} for each argument, module-qualified
     * @param args terms replacing the {@code ?}s in order
     * @return the bindings of the first solution, or null when the goal fails
     * @throws PlannerTimeoutException when the goal runs past the time limit
     * @throws PolicyException when the goal raises a Prolog error
     */
    public Map<String, Term> once(String goal, Term... args) {
        goals.increment();
        return engine.call(() -> {
            double seconds = timeLimit.toMillis() / 1000.0;
            Term[] all = new Term[args.length + 1];
            all[0] = new org.jpl7.Float(seconds);
            System.arraycopy(args, 0, all, 1, args.length);
            try {
                return new Query(parsed(goal).putParams(all)).oneSolution();
            } catch (PrologException e) {
                RuntimeException why = translate(goal, e);
                if (why instanceof PlannerTimeoutException) {
                    String site = loopSite(goal, args);
                    if (site != null) {
                        why = new PlannerTimeoutException(why.getMessage() + "; the rule that keeps running is "
                                + site + " (kbh check --kb " + policyDir + " checks the folder)");
                    }
                }
                throw why;
            }
        });
    }

    /**
     * A goal ran past its time limit: asks kbh_check.pl which rule of the Policy-Base keeps running (the goal runs
     * again for a moment under SWI-Prolog's profiler, its changes undone), as kbh check names a loop. On the
     * Prolog thread, on an error path only.
     *
     * @return "user_rank/2 (FILE:LINE)", or null when no rule is named (a knowledge base too large, say)
     */
    private String loopSite(String goal, Term[] args) {
        try {
            Path check = KbhHome.get().resolve("src/main/prolog/kbh_check.pl");
            new Query("use_module(?)", new Term[] {new Atom(check.toString())}).hasSolution();
            Term g = org.jpl7.Util.textToTerm("user:(" + goal + ")").putParams(args);
            Map<String, Term> r = new Query("kbh_check:kbh_loop_site(?, ?, T)",
                    new Term[] {new Atom(policyDir.toString()), g}).oneSolution();
            return r == null ? null : Terms.text(r.get("T"));
        } catch (PrologException | IllegalArgumentException e) {
            LOG.debug("no loop site for {}", goal, e);
            return null;
        }
    }

    /**
     * @return the goal under the time limit as a term with its {@code ?}s, parsed once: JPL parses a goal's
     *     text in Prolog on every {@code new Query(text, args)}, about 10 us of each call (measured beside
     *     a query built from a term), while a plan asks the same few goals again and again
     */
    private Term parsed(String goal) {
        return parsedGoals.computeIfAbsent(goal, g -> org.jpl7.Util.textToTerm("kbh_java:kbh_call_with_time_limit(?, user:(" + g + "))"));
    }

    /**
     * Asks a goal with the facts of one EDB predicate for this question only (kbh_java:kbh_with_facts/4): they
     * are asserted, the goal is asked once, and the facts the predicate had before are put back, in one call.
     *
     * @param facts the facts of module:name/arity for this question
     * @param goal as for {@link #once}, its {@code ?}s filled from args
     */
    public Map<String, Term> onceWith(String module, String name, int arity, List<Term> facts, String goal,
            Term... args) {
        factsWritten.add(facts.size());
        Term[] all = new Term[args.length + 3];
        all[0] = new Atom(module);
        all[1] = new Compound("/", new Term[] {new Atom(name), new org.jpl7.Integer(arity)});
        all[2] = Term.termArrayToList(facts.toArray(new Term[0]));
        System.arraycopy(args, 0, all, 3, args.length);
        return once("kbh_java:kbh_with_facts(?, ?, ?, (" + goal + "))", all);
    }

    /** @return true when the goal has a solution (see {@link #once}) */
    public boolean holds(String goal, Term... args) {
        return once(goal, args) != null;
    }

    /** @return how many goals this Policy-Base was asked so far (each {@link #once}, {@link #holds}, fact change) */
    public long goalsAsked() {
        return goals.sum();
    }

    /**
     * @return the logical inferences SWI-Prolog counted so far (statistics/2): the Prolog work of the questions
     *     asked, to count, not to time
     */
    public long inferences() {
        return once("statistics(inferences, I)").get("I").longValue();
    }

    /** Counts the changes of knowledge (a person's facts, who is absent): what an answer kept since is made under. */
    private final java.util.concurrent.atomic.AtomicLong knowledgeVersion = new java.util.concurrent.atomic.AtomicLong();

    /**
     * Says that the Policy-Base's knowledge changed (facts a panel or a scenario replaced, not the memory's, which
     * every planning call brings): answers kept from before are to be asked again. Every supervisor of a fleet sees it.
     */
    public void knowledgeChanged() {
        knowledgeVersion.incrementAndGet();
    }

    /** @return the number of changes of knowledge so far ({@link #knowledgeChanged}) */
    public long knowledgeVersion() {
        return knowledgeVersion.get();
    }

    /** @return how many EDB facts {@link #replaceFacts} wrote so far: the work of the scratch-pad EDB */
    public long factsWritten() {
        return factsWritten.sum();
    }

    /**
     * Replaces the facts of one dynamic EDB predicate.
     *
     * @param module the facts module, e.g. "object_facts"
     * @param name the predicate name, e.g. "object"
     * @param arity its arity
     * @param facts the new facts, each a compound name/arity
     */
    public void replaceFacts(String module, String name, int arity, List<Term> facts) {
        goals.increment();
        factsWritten.add(facts.size());
        engine.call(() -> {
            Term indicator = new Compound("/", new Term[] {new Atom(name), new org.jpl7.Integer(arity)});
            Term list = Term.termArrayToList(facts.toArray(new Term[0]));
            new Query("kbh_java:kbh_replace_facts(?, ?, ?)", new Term[] {new Atom(module), indicator, list})
                    .hasSolution();
            return null;
        });
    }

    /**
     * Reads the clauses of a facts file ({@code .P} syntax) without loading it.
     *
     * @return the facts, directives left out
     * @throws FactsFileException naming file and line of the first clause that does not parse
     */
    public static List<Term> readFactsFile(Path file) {
        List<Term> out = new ArrayList<>();
        for (Term pair : readFactsWithLines(file)) {
            out.add(pair.arg(1));
        }
        return out;
    }

    /**
     * Reads the clauses of a facts file with the line each starts on.
     *
     * @return terms {@code Fact-Line}
     * @throws FactsFileException naming file and line of the first clause that does not parse
     */
    public static List<Term> readFactsWithLines(Path file) {
        if (!Files.isRegularFile(file)) {
            throw new FactsFileException(file + ": file not found");
        }
        checkCarried(file);
        PrologEngine engine = PrologEngine.get();
        return engine.call(() -> {
            Path support = KbhHome.get().resolve("src/main/prolog/kbh_java.pl");
            new Query("use_module(?)", new Term[] {new Atom(support.toString())}).hasSolution();
            Map<String, Term> r = new Query("kbh_java:kbh_read_terms(?, Terms, Errors)",
                    new Term[] {new Atom(file.toAbsolutePath().toString())}).oneSolution();
            List<String> errors = Terms.strings(r.get("Errors"));
            if (!errors.isEmpty()) {
                throw new FactsFileException(errors.get(0));
            }
            return new ArrayList<>(Arrays.asList(r.get("Terms").listToTermArray()));
        });
    }

    /**
     * Refuses, before Prolog reads it, a facts file that is not UTF-8 (SWI-Prolog would only warn and read
     * something else), that holds a character JPL cannot bring back to Java unchanged, or whose brackets nest
     * so deep that SWI-Prolog's reader would overflow the Prolog thread's stack.
     */
    private static void checkCarried(Path file) {
        String text;
        try {
            text = kbh.util.TextFiles.read(file);
        } catch (java.io.IOException e) {
            throw new FactsFileException(file + ": cannot read (" + kbh.util.TextFiles.why(e) + ")");
        }
        int at = Terms.uncarriedAt(text);
        if (at >= 0) {
            throw new FactsFileException(file + ":" + lineOf(text, at) + ": " + Terms.uncarriedWhy(text, at));
        }
        int deep = Terms.tooDeepAt(text);
        if (deep >= 0) {
            throw new FactsFileException(file + ":" + lineOf(text, deep) + ": " + Terms.tooDeepWhy());
        }
    }

    private static long lineOf(String text, int at) {
        return text.substring(0, at).chars().filter(ch -> ch == '\n').count() + 1;
    }

    private static String indicator(Term t) {
        return t.isCompound() && t.name().equals("/") && t.arity() == 2 ? Terms.text(t.arg(1)) + "/" + Terms.text(t.arg(2))
                : t.toString();
    }

    /** @return true for a loader message that is a warning ("file:line: warning: ..."), not an error */
    public static boolean isWarning(String message) {
        return message.contains(": warning: ") && !message.contains(": error: ");
    }

    private RuntimeException translate(String goal, PrologException e) {
        Term t = e.term();
        if (t.isAtom() && t.name().equals("time_limit_exceeded")) {
            return new PlannerTimeoutException("the planner ran past its time limit of "
                    + timeLimit.toMillis() + " ms on " + goal.replace("?", "_")
                    + " (a policy that loops, or a knowledge base too large; raise --time-limit)");
        }
        if (t.isCompound() && t.name().equals("error") && t.arg(1).isCompound()
                && t.arg(1).name().equals("existence_error") && Terms.text(t.arg(1).arg(1)).equals("procedure")) {
            Term pi = t.arg(1).arg(2);
            String what = pi.isCompound() && pi.name().equals(":") ? Terms.text(pi.arg(1)) + ":" + indicator(pi.arg(2))
                    : indicator(pi);
            List<String> callers = Terms.strings(new Query("kbh_loader:kbh_undefined_calls(?, Es)",
                    new Term[] {new Atom(policyDir.toString())}).oneSolution().get("Es"));
            if (!callers.isEmpty()) {
                // A rule of the Policy-Base calls what no module defines: name that rule's file and line.
                return new PolicyException("the Policy-Base in " + policyDir + " has an error: " + callers.get(0)
                        + (callers.size() > 1 ? " (and " + (callers.size() - 1) + " more)" : ""));
            }
            return new PolicyException("the Policy-Base in " + policyDir + " has no " + what
                    + ", which KBH needs for " + goal.replace("?", "_")
                    + " (is --kb the right folder for this scenario?)");
        }
        if (t.isCompound() && t.name().equals("error") && t.arg(1).isCompound()
                && t.arg(1).name().equals("representation_error") && Terms.text(t.arg(1).arg(1)).equals("code_point")) {
            // A person's text (a request typed at the console, a fact sent to the server) with an emoji in it.
            return new PolicyException("a text given to the planner cannot be used: it holds a character beyond"
                    + " U+FFFF (such as an emoji), which KBH's Prolog bridge (JPL 7.6.1) cannot carry");
        }
        return new PolicyException("the Policy-Base raised an error on " + goal.replace("?", "_") + ": " + t);
    }
}
