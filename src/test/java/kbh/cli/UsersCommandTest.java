package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import kbh.server.auth.Secrets;
import kbh.server.store.Store;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** {@code kbh users} on a real data folder: secrets from standard input, hashed; a mistyped folder is not made. */
class UsersCommandTest {
    private static String run(Path data, String stdin, int expect, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        CommandLine cl = new CommandLine(new UsersCommand());
        for (CommandLine sub : cl.getSubcommands().values()) {
            UsersCommand.Sub s = (UsersCommand.Sub) sub.getCommand();
            s.out = new PrintStream(out, true, StandardCharsets.UTF_8);
            s.in = new ByteArrayInputStream(stdin.getBytes(StandardCharsets.UTF_8));
        }
        String[] all = new String[args.length + 2];
        System.arraycopy(args, 0, all, 0, args.length);
        all[args.length] = "--data";
        all[args.length + 1] = data.toString();
        int code = cl.execute(all);
        String said = out.toString(StandardCharsets.UTF_8);
        assertEquals(expect, code, said);
        return said;
    }

    @Test
    void anIdThePolicyBaseGivesNoRoleIsRefusedWithTheIdsItKnows() throws Exception {
        Path data = Files.createTempDirectory("kbh-users");
        try (Store store = Store.open(data)) {
            // what a running server records of its access policy (ServeCommand, at start and after fact changes)
            store.putSetting(Store.KNOWN_USERS, "d01,manager,n01,operator,p01");
        }
        String said = run(data, "", 1, "add", "zz9", "--stdin");
        assertTrue(said.contains("the Policy-Base the server runs gives zz9 no role, so zz9 could not log in; it knows"
                + " d01, manager, n01, operator, p01."), said);
        assertTrue(run(data, "", 1, "add", "n0l", "--stdin").contains("(did you mean n01?)"));
        assertTrue(run(data, "nurse-secret-1\n", 0, "add", "n01", "--stdin").contains("added n01"));
        assertFalse(run(data, "", 0, "list").contains("zz9"), "nothing was added for zz9");
    }

    @Test
    void addPasswdListRemove() throws Exception {
        Path data = Files.createTempDirectory("kbh-users");
        Store.open(data).close(); // the folder a first kbh serve makes
        assertTrue(run(data, "nurse-secret-1\n", 0, "add", "n01", "--stdin").contains("added n01"));
        try (Store store = Store.open(data)) {
            assertTrue(Secrets.verify("nurse-secret-1", store.user("n01").secretHash()));
        }
        run(data, "", 1, "add", "n01", "--stdin");
        run(data, "short\n", 2, "passwd", "n01", "--stdin");
        run(data, "brand-new-secret\n", 0, "passwd", "n01", "--stdin");
        try (Store store = Store.open(data)) {
            assertTrue(Secrets.verify("brand-new-secret", store.user("n01").secretHash()));
            assertFalse(Secrets.verify("nurse-secret-1", store.user("n01").secretHash()));
        }
        assertTrue(run(data, "", 0, "list").contains("n01"));
        run(data, "", 2, "add", "Bad Id", "--stdin");
        run(data, "", 0, "remove", "n01");
        assertFalse(run(data, "", 0, "list").contains("n01"));
        run(data, "", 1, "remove", "n01");
    }

    @Test
    void aMistypedFolderIsNotMade() throws Exception {
        Path missing = Files.createTempDirectory("kbh-users").resolve("no-such-folder");
        assertTrue(run(missing, "x\n", 2, "add", "n01", "--stdin").contains("no data folder"));
        assertFalse(Files.exists(missing));
    }
}
