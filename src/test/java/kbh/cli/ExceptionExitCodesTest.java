package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import kbh.hri.remote.RemoteException;
import kbh.planner.FactsFileException;
import kbh.planner.PlannerTimeoutException;
import kbh.planner.PolicyException;
import kbh.planner.PolicyLoadException;
import kbh.planner.PrologUnavailableException;
import kbh.scenario.ScenarioFileException;
import kbh.server.store.StoreException;
import kbh.world.WorldFileException;
import org.junit.jupiter.api.Test;

/** The README's exit codes, as picocli's exception mapper gives them: 1 refused, 2 bad input, 3 environment. */
class ExceptionExitCodesTest {
    private static int code(Throwable e) {
        return ExceptionExitCodes.INSTANCE.getExitCode(e);
    }

    @Test
    void eachFailureHasTheDocumentedExitCode() {
        assertEquals(1, code(new PolicyException("refused")));
        assertEquals(1, code(new PlannerTimeoutException("over 2000 ms")));
        assertEquals(2, code(new PolicyLoadException("syntax error", List.of())));
        assertEquals(2, code(new FactsFileException("objects.P:1: bad")));
        assertEquals(2, code(new WorldFileException("a.world:3", "bad size")));
        assertEquals(2, code(new ScenarioFileException("x.scenario:2: a quote is not closed")));
        assertEquals(2, code(new StoreException("not a data folder")));
        assertEquals(2, code(new RobotSetup.BadOption("--speed must be positive")));
        assertEquals(2, code(new IllegalArgumentException("unknown case '9'")));
        assertEquals(3, code(new PrologUnavailableException("no libswipl", null)));
        assertEquals(3, code(new NoClassDefFoundError("org/jpl7/Term")));
        assertEquals(3, code(new RemoteException(0, "is kbh serve running there?")));
    }

    @Test
    void theCommandLineAsksTheMapper() {
        assertEquals(ExceptionExitCodes.INSTANCE, Kbh.commandLine().getExitCodeExceptionMapper());
        assertEquals(ExceptionExitCodes.INSTANCE,
                Kbh.commandLine().getSubcommands().get("plan").getExitCodeExceptionMapper());
        CliRunner r = CliRunner.run("plan", "office", "--case", "9");
        assertEquals(2, r.code(), r.err());
        assertEquals("kbh: unknown case '9': the thesis's office cases are 1a, 1b, 2, 3\n", r.err());
    }
}
