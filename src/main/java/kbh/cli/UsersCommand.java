package kbh.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.concurrent.Callable;
import kbh.server.UserAdmin;
import kbh.server.auth.Secrets;
import kbh.server.store.Store;
import kbh.server.store.StoreException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code kbh users add|remove|passwd|list}: the accounts of a server's data
 * folder. Secrets are read from standard input with --stdin (for scripts), or
 * typed twice on a terminal; a new account without either gets a fresh
 * random secret, shown once.
 */
@Command(name = "users", mixinStandardHelpOptions = true,
        description = "Manage the accounts of kbh serve's data folder (it may run meanwhile).",
        subcommands = {UsersCommand.Add.class, UsersCommand.Remove.class, UsersCommand.Passwd.class,
            UsersCommand.ListUsers.class})
public final class UsersCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        System.out.println("kbh users: say add ID, remove ID, passwd ID or list, with --data DIR (kbh users --help)");
        return ExitCodes.BAD_INPUT;
    }

    /** Options every subcommand has. */
    abstract static class Sub implements Callable<Integer> {
        @Option(names = "--data", paramLabel = "DIR", defaultValue = "kbh-data",
                description = "The server's data folder (default: ${DEFAULT-VALUE}).")
        Path data;

        PrintStream out = System.out;
        InputStream in = System.in;

        @Override
        public Integer call() {
            if (!folderExists()) {
                return ExitCodes.BAD_INPUT;
            }
            try (Store store = Store.open(data)) {
                return run(store);
            } catch (StoreException e) {
                out.println("kbh: " + kbh.util.Printable.of(e.getMessage()));
                return ExceptionExitCodes.INSTANCE.getExitCode(e);
            }
        }

        abstract int run(Store store);

        /** @return false (and says so) when there is no data folder: users are never made in a mistyped one */
        boolean folderExists() {
            if (!Files.isRegularFile(data.resolve(Store.FILE))) {
                out.println("kbh: no data folder at " + data + " (start kbh serve --data " + data + " once, or give"
                        + " --data DIR)");
                return false;
            }
            return true;
        }

        /** @return the secret from stdin or typed twice on the terminal, or null (said why) */
        String readSecret(boolean stdin, String id) {
            String secret;
            if (stdin) {
                try {
                    secret = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8)).readLine();
                } catch (IOException e) {
                    secret = null;
                }
                if (secret == null) {
                    out.println("kbh: --stdin read no line: pipe the secret in, e.g. echo SECRET | kbh users ...");
                    return null;
                }
            } else if (System.console() != null) {
                char[] a = System.console().readPassword("new secret for %s: ", id);
                char[] b = System.console().readPassword("again: ");
                if (a == null || b == null || !new String(a).equals(new String(b))) {
                    out.println("kbh: the two secrets differ; nothing was changed");
                    return null;
                }
                secret = new String(a);
            } else {
                out.println("kbh: no terminal to type the secret on: give --stdin and pipe it in");
                return null;
            }
            String why = Secrets.weakness(secret);
            if (why != null) {
                out.println("kbh: " + why + "; nothing was changed");
                return null;
            }
            return secret;
        }

        /** @return the id, or null (said why) when it cannot be one */
        String checkedId(String id) {
            String why = UserAdmin.idProblem(id);
            if (why != null) {
                out.println("kbh: " + why);
                return null;
            }
            return id;
        }
    }

    @Command(name = "add", mixinStandardHelpOptions = true, description = "Add an account.")
    static final class Add extends Sub {
        @Parameters(paramLabel = "ID", description = "The user id, as in the Policy-Base (d01, n01, secretary...).")
        String id;

        @Option(names = "--stdin", description = "Read the secret from standard input.")
        boolean stdin;

        @Override
        int run(Store store) {
            if (checkedId(id) == null) {
                return ExitCodes.BAD_INPUT;
            }
            if (store.user(id) != null) {
                out.println("kbh: there is a user " + id + " already (kbh users passwd " + id + " sets a new secret)");
                return ExitCodes.REJECTED;
            }
            String noRole = kbh.server.UserAdmin.noRole(id, store);
            if (noRole != null) {
                out.println("kbh: " + noRole);
                return ExitCodes.REJECTED;
            }
            boolean generated = !stdin && System.console() == null;
            String secret = generated ? Secrets.generate() : readSecret(stdin, id);
            if (secret == null) {
                return ExitCodes.BAD_INPUT;
            }
            store.addUser(id, Secrets.hash(secret));
            store.audit(null, "add user", "allowed", null, id + ", by kbh users");
            out.println("added " + id + (generated ? " with the secret " + secret + " (shown only now)" : ""));
            return ExitCodes.OK;
        }
    }

    @Command(name = "remove", mixinStandardHelpOptions = true, description = "Remove an account.")
    static final class Remove extends Sub {
        @Parameters(paramLabel = "ID")
        String id;

        @Override
        int run(Store store) {
            if (!store.removeUser(id)) {
                out.println("kbh: there is no user " + id);
                return ExitCodes.REJECTED;
            }
            store.audit(null, "remove user", "allowed", null, id + ", by kbh users");
            out.println("removed " + id + " (a server that runs ends their sessions and event streams at once)");
            return ExitCodes.OK;
        }
    }

    @Command(name = "passwd", mixinStandardHelpOptions = true, description = "Set an account's secret.")
    static final class Passwd extends Sub {
        @Parameters(paramLabel = "ID")
        String id;

        @Option(names = "--stdin", description = "Read the new secret from standard input.")
        boolean stdin;

        @Override
        int run(Store store) {
            if (store.user(id) == null) {
                out.println("kbh: there is no user " + id + " (kbh users add " + id + " makes one)");
                return ExitCodes.REJECTED;
            }
            String secret = readSecret(stdin, id);
            if (secret == null) {
                return ExitCodes.BAD_INPUT;
            }
            store.setSecret(id, Secrets.hash(secret));
            store.audit(null, "set secret", "allowed", null, id + ", by kbh users");
            out.println("set a new secret for " + id + (id.equals("manager") ? "" : "; their lock, if any, is lifted")
                    + "; a server that runs ends their sessions at once");
            return ExitCodes.OK;
        }
    }

    @Command(name = "list", mixinStandardHelpOptions = true, description = "List the accounts.")
    static final class ListUsers extends Sub {
        @Override
        int run(Store store) {
            long now = System.currentTimeMillis();
            for (Store.UserRow u : store.users()) {
                out.println(String.format("  %-12s since %s%s", u.id(), u.createdAt(), u.lockedUntil() > now
                        ? ", locked until " + Instant.ofEpochMilli(u.lockedUntil()) : ""));
            }
            return ExitCodes.OK;
        }
    }
}
