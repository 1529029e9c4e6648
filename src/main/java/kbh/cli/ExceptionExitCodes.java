package kbh.cli;

import kbh.bench.ApiBenchmark;
import kbh.hri.remote.RemoteException;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.planner.PrologUnavailableException;
import picocli.CommandLine;

/**
 * Which exit code of the README's "Exit codes" a failure means, in one place for every subcommand: picocli
 * asks it for whatever a command throws ({@link Kbh#commandLine()}), and a command that catches a failure
 * to word it itself asks it too.
 */
final class ExceptionExitCodes implements CommandLine.IExitCodeExceptionMapper {
    /** The one mapper; it holds no state. */
    static final ExceptionExitCodes INSTANCE = new ExceptionExitCodes();

    private ExceptionExitCodes() {
    }

    @Override
    public int getExitCode(Throwable e) {
        if (e instanceof PrologUnavailableException || e instanceof LinkageError || e instanceof RemoteException) {
            return ExitCodes.ENVIRONMENT; // SWI-Prolog or JPL missing, no server where --connect points
        }
        if (e instanceof ApiBenchmark.Failure f) {
            return f.environment() ? ExitCodes.ENVIRONMENT : ExitCodes.REJECTED;
        }
        if (e instanceof PlannerTimeoutException || e instanceof PolicyException) {
            return ExitCodes.REJECTED; // the Policy-Base answered no, or not in time
        }
        // A bad Policy-Base, facts, world or scenario file, a bad option, an unreadable data folder; and,
        // as before, whatever else a command did not foresee is reported as a bad input with its message.
        return ExitCodes.BAD_INPUT;
    }
}
