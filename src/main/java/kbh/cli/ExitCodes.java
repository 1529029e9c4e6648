package kbh.cli;

/** Exit codes shared by every {@code kbh} subcommand (README, "Exit codes"). */
public final class ExitCodes {
    /** The command did what was asked. */
    public static final int OK = 0;
    /** A request or plan was rejected by the policies, or a goal was not reached. */
    public static final int REJECTED = 1;
    /** {@code kbh diff}: the two folders plan some cases differently (0: none; like diff(1), 2 when it cannot tell). */
    public static final int DIFFERENT = 1;
    /** kbh check found errors in a Policy-Base folder (what a KBA fixes before the staff meet them). */
    public static final int CHECK_ERRORS = 1;
    /** Bad usage or a bad input file (world, policy, facts, scenario). */
    public static final int BAD_INPUT = 2;
    /** The environment is missing something (SWI-Prolog, JPL). */
    public static final int ENVIRONMENT = 3;

    private ExitCodes() {
    }
}
