package kbh.hri;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.Arrays;
import java.util.List;
import kbh.testing.FuzzBudget;
import kbh.testing.Hostile;
import kbh.testing.OneLineError;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.statistics.Statistics;

/**
 * The HRI console's lines fuzzed (issue 15), through the entry points that take
 * a whole typed line: {@link ConsoleCommands#parse} gives a command or one
 * sentence for any line, and a whole hospital console session of mutated and
 * random lines answers each, never with Java's text, and closes normally.
 */
@AddLifecycleHook(FuzzBudget.class)
class ConsoleLineFuzzTest {
    private static final Duration LIMIT = Duration.ofSeconds(2);
    /** A session starts the supervisor's threads and a Policy-Base: seconds, under load more. */
    private static final Duration SESSION_LIMIT = Duration.ofSeconds(90);

    /** Lines a nurse, a doctor or a patient types, good and bad (HospitalConsoleTest). */
    private static final List<String> TYPED = List.of("login p02", "login n01", "login d01",
            "request info p03 femaleWard maleWard", "request medicine p02 nursesRoom femaleWard",
            "request guide p03 doctorsRoom \"VIP Cabin\"", "r guide p03 102 'VIP Cabin'", "schedule", "reschedule",
            "status", "people", "places", "why", "cancel 1", "brake", "release", "help", "st", "wait 5", "shedule",
            "login", "cancel one", "request \"Female Ward");

    @Property(tries = 300)
    void anyLineIsACommandOrOneSentence(@ForAll("lines") String line) {
        var r = OneLineError.expect(LIMIT, line, RuntimeException.class, () -> ConsoleCommands.parse(line));
        ConsoleCommands.Parsed p = r.result();
        assertTrue(r.accepted(), "parse threw " + r.error());
        Statistics.label("outcome").collect(p.error() != null ? "refused" : p.line() == null ? "blank" : "command");
        if (p.error() != null) {
            OneLineError.assertOneLine(p.error(), line);
            assertEquals(null, p.line());
        } else if (p.line() != null) {
            assertTrue(ConsoleCommands.NAMES.contains(p.line().command()), p.line().toString());
        } else {
            assertTrue(line.isBlank(), "a line that is not blank parsed to nothing: '" + line + "'");
        }
    }

    @Property(tries = 6)
    void aSessionOfHostileLinesAnswersEachAndCloses(@ForAll("sessions") List<String> lines) {
        String script = String.join("\n", lines) + "\nstatus\nquit\n";
        var r = OneLineError.expect(SESSION_LIMIT, script, RuntimeException.class,
                () -> ConsoleRun.run(script, "--speed", "400"));
        assertTrue(r.accepted(), "the console threw " + r.error());
        ConsoleRun run = r.result();
        assertEquals(0, run.exitCode, run.output);
        assertTrue(run.output.contains("KBH console closed."), run.output);
        for (String out : run.lines) {
            if (!out.startsWith("kbh> ")) {
                OneLineError.assertOneLine(out.isBlank() ? "(blank)" : out, script);
            }
        }
    }

    /** A word quoted in the answer to an unknown command was echoed with its control characters. */
    @Example
    void anUnknownCommandIsQuotedWithItsControlCharactersShown() {
        String error = ConsoleCommands.parse("\u001b[31mstatus\u0085").error();
        assertEquals("unknown command '\\u001b[31mstatus\\u0085'.", error.substring(0, error.indexOf(" Commands:")));
    }

    /** A pasted page of 400 KB without a blank took seconds in the edit distance, and was quoted whole. */
    @Example
    void aPastedPageIsAnsweredAtOnceAndCut() {
        String page = "(lo[1," + "1,".repeat(200_000);
        var r = OneLineError.expect(LIMIT, page, RuntimeException.class, () -> ConsoleCommands.parse(page));
        String error = r.result().error();
        assertTrue(error.startsWith("unknown command '(lo[1,1,1,") && error.length() < 300, error);
    }

    @Provide
    Arbitrary<String> lines() {
        return Arbitraries.oneOf(typedMutations(), Hostile.randomText().map(Hostile.Input::text))
                .map(ConsoleLineFuzzTest::asTyped);
    }

    @Provide
    Arbitrary<List<String>> sessions() {
        return lines().filter(ConsoleLineFuzzTest::endsSoon).list().ofMinSize(3).ofMaxSize(14);
    }

    private static Arbitrary<String> typedMutations() {
        return Hostile.mutationsOf(TYPED, List.of("login ", "request ", "cancel ", "wait ", "guide", "medicine",
                "info", "p03", "d01", "n01", "vipCabin", "\"Female Ward\"", "109", "0", "-1", "9999999999999"))
                .map(Hostile.Input::text);
    }

    /** @return the text as one typed line: a terminal's line reader never gives a line end or a BOM-less NUL */
    private static String asTyped(String text) {
        String[] parts = text.split("\\R", -1);
        return Arrays.stream(parts).filter(p -> !p.isBlank()).findFirst().orElse(parts[0]);
    }

    /** A person may wait for hours of simulated time; a session in the suite waits at most a minute. */
    private static boolean endsSoon(String line) {
        ConsoleCommands.Parsed p = ConsoleCommands.parse(line);
        if (p.line() == null || !p.line().command().equals("wait")) {
            return !(p.line() != null && p.line().command().equals("quit"));
        }
        List<String> a = p.line().args();
        return a.size() == 1 && a.get(0).strip().matches("\\d{1,2}");
    }
}
