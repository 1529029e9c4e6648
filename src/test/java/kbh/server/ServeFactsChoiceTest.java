package kbh.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.server.store.Store;
import kbh.util.KbhHome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * kbh serve --kb on a data folder that holds user facts already (issue 26, item 3): it says what it does with
 * them, and by default merges, so a KBA's new trainee nurse in the Policy-Base folder can be given an account
 * and log in, and nothing stored is lost; --facts keep and replace do what they say. One Policy-Base per JVM:
 * every run of this class serves the same overlay.
 */
class ServeFactsChoiceTest {
    /** What an earlier run stored: two of the hospital's users, the doctor renamed through the API. */
    private static final List<Store.FactRow> STORED = List.of(
            new Store.FactRow("user_facts:user/5", "d01", "user(d01,'A. Matin-Rahman',doctor,'Medical Officer',doctorsRoom)"),
            new Store.FactRow("user_facts:user/5", "n01", "user(n01,'A. Mim',nurse,'Senior Nurse',nursesRoom)"));

    /** One folder for the class: a JVM holds one Policy-Base, and each test's own folder would be another. */
    @TempDir
    static Path tmp;

    /** The hospital with one more user, trainee nurse n09, in its user_facts.P: an overlay. */
    private static Path withTrainee() throws IOException {
        Path kb = tmp.resolve("with-trainee");
        if (Files.isDirectory(kb)) {
            return kb;
        }
        Files.createDirectories(kb);
        Path hospital = KbhHome.policyBase("hospital");
        Files.writeString(kb.resolve("kbh_folder.P"), "base('" + hospital + "').\n");
        String users = Files.readString(hospital.resolve("user_facts.P"));
        Files.writeString(kb.resolve("user_facts.P"), users + "\nuser(n09, 'T. Rainee', nurse, 'Trainee Nurse', nursesRoom).\n");
        return kb;
    }

    private static Path storedData(String name) throws IOException {
        Path data = tmp.resolve(name);
        Files.createDirectories(data);
        try (Store store = Store.open(data)) {
            store.importFacts("user_facts:user/5", STORED);
            store.putSetting("imported user_facts:user/5", "2");
        }
        return data;
    }

    private static int addTrainee(TestServer server) throws Exception {
        return server.post("/api/users", server.manager(), "{\"user\":\"n09\",\"secret\":\"trainee-secret-9\"}").status();
    }

    @Test
    void mergeIsTheDefaultAndLosesNothing() throws Exception {
        Path kb = withTrainee();
        try (TestServer server = new TestServer(storedData("merge"), "--kb", kb.toString())) {
            assertTrue(server.output().contains("user_facts:user/5: 2 facts from the data folder, 6 added from the"
                    + " Policy-Base folder (p01, p02, p03, p04, p05, ...) (--facts merge)"), server.output());
            assertEquals(201, addTrainee(server), "the trainee of the folder has a role");
            assertEquals(200, server.post("/api/login", null, "{\"user\":\"n09\",\"secret\":\"trainee-secret-9\"}")
                    .status());
            String facts = server.get("/api/facts", server.manager()).raw();
            assertTrue(facts.contains("A. Matin-Rahman"), "the stored edit stays: " + facts);
        }
    }

    @Test
    void keepLeavesTheFoldersNewPeopleOutAndSaysSo() throws Exception {
        try (TestServer server = new TestServer(storedData("keep"), "--kb", withTrainee().toString(), "--facts",
                "keep")) {
            assertTrue(server.output().contains("user_facts:user/5: 2 facts from the data folder (--facts keep)"),
                    server.output());
            TestServer.Reply r = server.post("/api/users", server.manager(),
                    "{\"user\":\"n09\",\"secret\":\"trainee-secret-9\"}");
            assertEquals(422, r.status(), r.raw());
            assertTrue(r.body().get("error").asText().startsWith("the Policy-Base the server runs gives n09 no role"),
                    r.raw());
        }
    }

    @Test
    void replaceTakesTheFoldersFacts() throws Exception {
        try (TestServer server = new TestServer(storedData("replace"), "--kb", withTrainee().toString(), "--facts",
                "replace")) {
            assertTrue(server.output().contains("user_facts:user/5: 8 facts replaced by those of the Policy-Base folder"),
                    server.output());
            String facts = server.get("/api/facts", server.manager()).raw();
            assertTrue(facts.contains("'A. Matin'") && !facts.contains("Matin-Rahman"), facts);
            assertEquals(201, addTrainee(server));
        }
    }

    @Test
    void anotherWordIsNamedWithTheThree() throws Exception {
        kbh.cli.CliRunner r = kbh.cli.CliRunner.run("serve", "--data", tmp.resolve("x").toString(), "--facts", "both");
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("'both' is none of keep, replace, merge"), r.err());
    }
}
