package kbh.planner;

import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.jpl7.JPL;
import org.jpl7.Query;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The one SWI-Prolog engine of the process, owned by one dedicated thread.
 *
 * <p>Why one thread: JPL on Debian's SWI-Prolog 9.0.4 aborts the JVM when
 * two Java threads call into Prolog (DESIGN.md, "JPL ... measured facts"),
 * even under a lock. Every Prolog call in KBH is therefore posted here with
 * {@link #call(Callable)}; the caller blocks until the answer is back.
 */
public final class PrologEngine {
    private static final Logger LOG = LoggerFactory.getLogger(PrologEngine.class);
    private static PrologEngine instance;

    /** The native stack of the one Prolog thread, as large as swipl's main thread has (ulimit -s). */
    static final long PROLOG_STACK_BYTES = 64L * 1024 * 1024;

    private final ExecutorService prologThread;
    /** SWI-Prolog's start on the Prolog thread: its version, or the failure that every caller then meets. */
    private final Future<String> started;

    private PrologEngine() {
        prologThread = Executors.newSingleThreadExecutor(r -> {
            // SWI-Prolog's reader and JPL's term conversion recurse on the C stack of the calling thread: with a
            // Java thread's default 1 MB a fact nested about 1,800 deep killed the JVM (swipl's own 8 MB is fine).
            Thread t = new Thread(null, r, "prolog", PROLOG_STACK_BYTES);
            t.setDaemon(true);
            return t;
        });
        started = prologThread.submit(PrologEngine::initOnPrologThread);
    }

    /**
     * Starts SWI-Prolog on its thread and returns at once. A one-shot command calls this before its command line
     * is parsed, so that JPL's start (about 70 ms) runs on the second core while picocli builds its model (about
     * 100 ms); {@link #get()} then waits for whatever is left of it (docs/performance.md, "Start-up").
     */
    public static synchronized void startEarly() {
        if (instance == null) {
            instance = new PrologEngine();
            // KBH's support files (half of them SWI-Prolog's XSB dialect, about 28 ms) do not depend on the
            // Policy-Base either. A failure here is met again, and reported, where the Policy-Base loads.
            instance.prologThread.submit(() -> {
                try {
                    KBPlanner.loadSupportFiles();
                } catch (RuntimeException | LinkageError e) {
                    LOG.debug("support files not loaded early: {}", e.toString());
                }
            });
        }
    }

    /** Starts SWI-Prolog when nothing has yet. */
    private static synchronized PrologEngine started() {
        if (instance == null) {
            instance = new PrologEngine();
        }
        return instance;
    }

    /**
     * @return the process's engine, started: SWI-Prolog is started on first use
     * @throws PrologUnavailableException when SWI-Prolog or JPL cannot be loaded
     */
    public static PrologEngine get() {
        PrologEngine engine = started();
        engine.version();
        return engine;
    }

    /**
     * @return SWI-Prolog's version as "9.0.4", once it has started
     * @throws PrologUnavailableException when SWI-Prolog or JPL could not be loaded
     */
    public String version() {
        return await(started);
    }

    /**
     * Runs work on the Prolog thread and waits for it.
     *
     * @param work code that may use JPL freely (it runs on the Prolog thread)
     * @return what work returned
     */
    public <T> T call(Callable<T> work) {
        return submit(work);
    }

    private <T> T submit(Callable<T> work) {
        if (Thread.currentThread().getName().equals("prolog")) {
            try {
                return work.call();
            } catch (RuntimeException e) {
                throw e;
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        }
        return await(prologThread.submit(work));
    }

    private static <T> T await(Future<T> f) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for Prolog", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException re) {
                throw re;
            }
            if (cause instanceof LinkageError le) {
                throw new PrologUnavailableException(describe(le), le);
            }
            throw new IllegalStateException(cause);
        }
    }

    private static String initOnPrologThread() {
        try {
            JPL.setDefaultInitArgs(new String[] {"swipl", "--no-signals", "--no-packs", "-q"});
            JPL.init();
        } catch (LinkageError e) {
            throw new PrologUnavailableException(describe(e), e);
        }
        // Native packages such as library(time) need libswipl's symbols global;
        // without this, loading them drops into the debugger and the JVM exits.
        // Debian 12 ships libswipl.so.9; other installations may name it differently.
        new Query("(catch(open_shared_object('libswipl.so.9', _, [global]), _, fail) -> true"
                + " ; catch(open_shared_object('libswipl.so', _, [global]), _, true))").hasSolution();
        new Query("set_prolog_flag(debug_on_error, false)").hasSolution();
        new Query("set_prolog_flag(report_error, false)").hasSolution();
        new Query("use_module(library(time))").hasSolution();
        String v = new Query("current_prolog_flag(version, V)").oneSolution().get("V").toString();
        int n = Integer.parseInt(v);
        String dotted = (n / 10000) + "." + (n / 100 % 100) + "." + (n % 100);
        LOG.debug("SWI-Prolog {} started through JPL {}", dotted, JPL.version_string());
        return dotted;
    }

    private static String describe(LinkageError e) {
        return "SWI-Prolog's Java interface (JPL) could not be loaded (" + e.getMessage()
                + "). Install it: apt-get install swi-prolog-nox swi-prolog-java";
    }
}
