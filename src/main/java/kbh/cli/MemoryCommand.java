package kbh.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.time.format.DateTimeParseException;
import java.util.concurrent.Callable;
import kbh.memory.LongTermMemory;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code kbh memory show|export|forget}: what the robot's Memory Manager remembers, in a memory file of headless
 * runs ({@code --memory FILE}) or a {@code kbh serve} data folder.
 */
@Command(name = "memory", mixinStandardHelpOptions = true,
        description = "Show, export or erase what the robot remembers (a --memory FILE, or a kbh serve data folder).",
        subcommands = {MemoryCommand.Show.class, MemoryCommand.Export.class, MemoryCommand.Forget.class})
public final class MemoryCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        spec.commandLine().getOut().println("kbh memory: say show, export or forget with a memory FILE or data"
                + " folder (kbh memory --help)");
        return ExitCodes.BAD_INPUT;
    }

    /** What every subcommand has: the memory, as a file or a data folder. */
    abstract static class Sub implements Callable<Integer> {
        @Spec
        CommandSpec spec;

        @Parameters(index = "0", paramLabel = "FILE|DIR", description = "A memory file, or a kbh serve data folder.")
        Path where;

        @Override
        public Integer call() throws IOException {
            Path file = Files.isDirectory(where) ? where.resolve(kbh.server.store.Store.FILE) : where;
            if (!Files.isRegularFile(file)) {
                throw new IllegalArgumentException(Files.isDirectory(where) ? where + " holds no "
                        + kbh.server.store.Store.FILE + ": not a kbh serve data folder" : "no memory file " + where
                        + " (a run with --memory FILE makes one)");
            }
            try (LongTermMemory ltm = LongTermMemory.open(file)) {
                return run(ltm, spec.commandLine().getOut());
            }
        }

        abstract int run(LongTermMemory ltm, PrintWriter out) throws IOException;
    }

    @Command(name = "show", mixinStandardHelpOptions = true,
            description = "The experiences remembered and what was learned from them, as a table or --json.")
    static final class Show extends Sub {
        @Option(names = "--json", description = "One JSON object: experiences, leg_durations, absence_rates.")
        boolean json;

        @Override
        int run(LongTermMemory ltm, PrintWriter out) {
            out.print(json ? MemoryText.json(ltm) : MemoryText.table(ltm));
            out.flush();
            return ExitCodes.OK;
        }
    }

    @Command(name = "export", mixinStandardHelpOptions = true,
            description = "The experiences as CSV: one line per leg driven (--what legs, the default), per experience,"
                    + " or per hand-over attempt.")
    static final class Export extends Sub {
        @Option(names = "--what", paramLabel = "legs|experiences|hand-overs", defaultValue = "legs",
                description = "What one line is (default: ${DEFAULT-VALUE}).")
        String what;

        @Option(names = {"-o", "--out"}, paramLabel = "FILE", description = "Write to FILE (default: standard output).")
        Path outFile;

        @Override
        int run(LongTermMemory ltm, PrintWriter out) throws IOException {
            MemoryText.Csv csv = MemoryText.csv(ltm, what);
            if (outFile == null) {
                out.print(csv.text());
                out.flush();
            } else {
                Files.writeString(outFile, csv.text());
                out.println("kbh memory: wrote " + csv.rows() + " line(s) to " + outFile);
            }
            return ExitCodes.OK;
        }
    }

    @Command(name = "forget", mixinStandardHelpOptions = true,
            description = "Erase everything recorded about one person (--person ID), or what was stored before a date"
                    + " (--before yyyy-mm-dd).")
    static final class Forget extends Sub {
        @Option(names = "--person", paramLabel = "ID", description = "Erase every record that mentions this person.")
        String person;

        @Option(names = "--before", paramLabel = "DATE", description = "Erase experiences stored before this date.")
        String before;

        @Override
        int run(LongTermMemory ltm, PrintWriter out) {
            if ((person == null) == (before == null)) {
                throw new IllegalArgumentException("say what to forget: --person ID or --before yyyy-mm-dd (one of them)");
            }
            if (person != null) {
                if (person.isBlank()) {
                    throw new IllegalArgumentException("--person needs a person's id, e.g. --person kim");
                }
                int n = ltm.forgetPerson(person);
                out.println("kbh memory: erased " + n + " experience(s) mentioning " + kbh.util.Printable.of(person)
                        + ", and every other record of them, from " + ltm.where());
                return ExitCodes.OK;
            }
            LocalDate date;
            try {
                date = LocalDate.parse(before);
            } catch (DateTimeParseException e) {
                throw new IllegalArgumentException("--before must be a date as yyyy-mm-dd, e.g. 2026-09-01, not '"
                        + kbh.util.Printable.of(before) + "'");
            }
            int n = ltm.forgetBefore(date);
            out.println("kbh memory: erased " + n + " experience(s) stored before " + date + " from " + ltm.where());
            return ExitCodes.OK;
        }
    }
}
