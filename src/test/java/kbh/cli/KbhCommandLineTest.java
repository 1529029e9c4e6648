package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Set;
import org.junit.jupiter.api.Test;

/** A run builds only the subcommand it runs; help, a typo and no subcommand get the whole tree. */
class KbhCommandLineTest {
    private static final Set<String> ALL = Set.of("plan", "diff", "diff-planner", "scenario", "console", "serve",
            "users", "memory", "goto", "world", "bench", "check", "doctor", "help");

    @Test
    void aNamedSubcommandIsTheOnlyOneBuilt() {
        assertEquals(Set.of("plan"), Kbh.commandLine("plan").getSubcommands().keySet());
        assertEquals(Set.of("doctor"), Kbh.commandLine("doctor").getSubcommands().keySet());
    }

    @Test
    void helpATypoAndOptionsGetEverySubcommand() {
        for (String first : new String[] {null, "help", "plam", "--help", "--debug"}) {
            assertEquals(ALL, Kbh.commandLine(first).getSubcommands().keySet(), String.valueOf(first));
        }
        CliRunner r = CliRunner.run("plam");
        assertTrue(r.err().contains("(did you mean plan?)"), r.err());
    }

    @Test
    void aMistypedCommandLineGetsItsMistakeNotTheWholeUsage() {
        CliRunner r = CliRunner.run("console", "office");
        assertEquals(2, r.code());
        // One line: the mistake, the option the word is a value of, where the usage is.
        assertEquals(java.util.List.of("kbh: Unmatched argument at index 1: 'office' (did you mean --world office or"
                + " --kind office?); see 'kbh console --help' for how to use it"), r.err().lines().toList());
    }
}
