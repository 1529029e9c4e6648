package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.function.Function;
import kbh.planner.FactsTable.Column;
import kbh.planner.FactsTable.Type;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServiceRequest;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.Person;
import kbh.testing.FuzzBudget;
import kbh.testing.FuzzFolder;
import kbh.testing.Hostile;
import kbh.testing.OneLineError;
import kbh.util.KbhHome;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.statistics.Statistics;
import net.jqwik.api.Example;
import net.jqwik.api.lifecycle.AddLifecycleHook;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * The facts readers fuzzed (issue 15): any objects, persons, rooms, requests or
 * users file, in Prolog facts or CSV, is read or refused with one line naming
 * the file and what is wrong, within seconds; and any fact text a server is sent
 * ({@code PUT /api/facts/...}, read by Prolog's {@code kbh_fact_text/5}) is a
 * fact or one sentence.
 */
@AddLifecycleHook(FuzzBudget.class)
class FactsFileFuzzTest {
    /** A whole facts file through Prolog: a 200,000-cell clause takes a second or two on a loaded machine. */
    private static final Duration LIMIT = Duration.ofSeconds(20);
    private static final Path PROLOG = KbhHome.get().resolve("src/main/prolog");
    private static Path dir;
    private static KBPlanner office;

    /** One kind of facts file and how KBH reads it. */
    private record Kind(String name, String extension, List<String> valid, Function<Path, List<?>> reader) {
        @Override
        public String toString() {
            return name + extension;
        }
    }

    private record Case(Kind kind, Hostile.Input input) {
    }

    @BeforeContainer
    static void start() throws IOException {
        dir = FuzzFolder.create("kbh-facts-fuzz");
        office = new KBPlanner(PROLOG.resolve("office"), Duration.ofSeconds(5));
    }

    @AfterContainer
    static void removeFiles() {
        FuzzFolder.delete(dir);
    }

    @Property(tries = 120)
    void aMutatedFactsFileIsReadOrRefusedInOneLine(@ForAll("mutatedFiles") Case c) throws IOException {
        readOrRefuse(c);
    }

    @Property(tries = 40)
    void anyTextAsAFactsFileIsReadOrRefusedInOneLine(@ForAll("randomFiles") Case c) throws IOException {
        readOrRefuse(c);
    }

    @Property(tries = 100)
    void aStoredFactIsReadOrRefusedInOneLine(@ForAll("factTexts") Hostile.Input text) {
        StoredFacts facts = new StoredFacts(office);
        var r = OneLineError.expect(LIMIT, text.text(), PolicyException.class, () -> facts.read(PERSON, text.text()));
        Statistics.label("outcome").collect(r.accepted() ? "accepted" : "refused");
        if (r.accepted()) {
            assertTrue(r.result().text().startsWith("person("), r.result().text());
            assertFalse(r.result().key().isEmpty(), "a fact without a key");
        }
    }

    // ---- what the fuzzing found, kept as examples

    /** A fact sent over several lines was quoted with its line break, making the error two lines. */
    @Example
    void aFactOnTwoLinesIsQuotedOnOne() {
        var r = OneLineError.expect(LIMIT, "", PolicyException.class, () -> new StoredFacts(office)
                .read(PERSON, "person(kim, 'B. Kim',\n 'Sr. Res. Scientist', 200407, 8408, 'Present'"));
        assertTrue(r.error().getMessage().contains("'B. Kim',\\n 'Sr."), r.error().getMessage());
    }

    /** A NUL made kbh_fact_text/5 fail, and Java said "Cannot invoke java.util.Map.get(Object)". */
    @Example
    void aFactWithANulCharacterIsRefusedInWords() {
        var r = OneLineError.expect(LIMIT, "", PolicyException.class, () -> new StoredFacts(office)
                .read(PERSON, "person(ali,'\u0000',d,1,2,p)."));
        assertTrue(r.error().getMessage().endsWith("it holds a NUL character (U+0000)"), r.error().getMessage());
    }

    /** An emoji raised representation_error inside JPL and the person read "instantiation_error ... split_string". */
    @Example
    void aFactWithAnEmojiIsRefusedInWords() {
        var r = OneLineError.expect(LIMIT, "", PolicyException.class, () -> new StoredFacts(office)
                .read(PERSON, "person(ali,'\ud83e\udd16',d,1,2,p)."));
        assertTrue(r.error().getMessage().contains("the character U+1F916 (beyond U+FFFF"), r.error().getMessage());
    }

    /** A facts file that is not UTF-8 was read anyway, SWI-Prolog printing "Illegal UTF-8 start" warnings. */
    @Example
    void aFactsFileThatIsNotUtf8IsRefused() throws IOException {
        Path f = dir.resolve("latin1.P");
        Files.write(f, "object(1,'Caf\u00e9',kim,0,0).\n".getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        var r = OneLineError.expect(LIMIT, "", FactsFileException.class, () -> DeliveryObject.read(f));
        assertEquals(f + ": cannot read (it is not UTF-8 text (a binary file, or another encoding?))",
                r.error().getMessage());
    }

    /** An emoji in a facts file came back from Prolog as another character: the receiver silently changed. */
    @Example
    void aFactsFileWithAnEmojiIsRefusedWithItsLine() throws IOException {
        Path f = dir.resolve("emoji.P");
        Files.writeString(f, "object(1,'Mail',kim,0,0).\nobject(2,'\ud83e\udd16',kim,0,0).\n");
        var r = OneLineError.expect(LIMIT, "", FactsFileException.class, () -> DeliveryObject.read(f));
        assertTrue(r.error().getMessage().startsWith(f + ":2: it holds the character U+1F916"), r.error().getMessage());
    }

    /**
     * 120,000 nested brackets overflowed SWI-Prolog's reader on the Prolog thread and killed the JVM (exit 139;
     * found by the -Pfuzz run); 60,000 were refused after reading.
     */
    @Example
    void bracketsNestedTooDeepForTheReaderAreRefusedBeforeIt() throws IOException {
        Path f = dir.resolve("deep.P");
        Files.writeString(f, "room(8406).\n1.{" + "{".repeat(120_000) + "}".repeat(120_000) + "}.\n");
        var r = OneLineError.expect(LIMIT, "", FactsFileException.class, () -> DeliveryObject.read(f));
        assertEquals(f + ":2: brackets nested more than 10,000 deep: a fact here needs a few", r.error().getMessage());
        var text = OneLineError.expect(LIMIT, "", PolicyException.class, () -> new StoredFacts(office)
                .read(PERSON, "person(" + "[".repeat(120_000) + "]".repeat(120_000) + ",b,c,1,2,d)"));
        assertTrue(text.error().getMessage().endsWith("brackets nested more than 10,000 deep: a fact here needs a few"),
                text.error().getMessage());
    }

    /** A quoted atom with a line break in a number's column was quoted raw in the message (found reading the code). */
    @Example
    void aValueWithALineBreakIsQuotedOnOneLine() throws IOException {
        Path f = dir.resolve("break.P");
        Files.writeString(f, "object('1\\n2','Mail',kim,0,0).\n");
        var r = OneLineError.expect(LIMIT, "", FactsFileException.class, () -> DeliveryObject.read(f));
        assertEquals(f + ":1: column id must be a whole number, got '1\\n2'", r.error().getMessage());
    }

    private static final StoredFacts.Kind PERSON = new StoredFacts.Kind("person_facts", "person", 6);

    private static void readOrRefuse(Case c) throws IOException {
        Path file = dir.resolve(c.kind().name() + c.kind().extension());
        Files.write(file, c.input().bytes());
        var r = OneLineError.expect(LIMIT, c.input().text(), FactsFileException.class,
                () -> c.kind().reader().apply(file));
        Statistics.label("outcome").collect(r.accepted() ? "accepted" : "refused");
        if (!r.accepted()) {
            assertTrue(r.error().getMessage().startsWith(file.toString()), "the error names the file: "
                    + r.error().getMessage());
        }
    }

    @Provide
    Arbitrary<Case> mutatedFiles() {
        return Arbitraries.of(kinds()).flatMap(k -> Hostile.mutationsOf(k.valid(), WORDS).map(i -> new Case(k, i)));
    }

    @Provide
    Arbitrary<Case> randomFiles() {
        return Arbitraries.of(kinds()).flatMap(k -> Hostile.randomText().map(i -> new Case(k, i)));
    }

    @Provide
    Arbitrary<Hostile.Input> factTexts() {
        return Hostile.mutationsOf(List.of("person(ali,'A. Ali','Director', 200404,8406,'Present').",
                "person(kim, 'B. Kim', 'Sr. Res. Scientist', 200407, 8408, 'Present')"), WORDS);
    }

    /** Words of the facts files, spliced in at random. */
    private static final List<String> WORDS = List.of("object(", "person(", "room(", "service_request(", "user(",
            ":- export object/5.", ":- dynamic person/6.", ":- import member/2 from lists.", "X", "_", "Mail",
            "id,category,receiver,confidential,urgent", "id,name,designation,start_date,room,attendance", "\"a,b\"",
            "\"\"\"", "0'\\\\", "'\\x41\\'", "\"string\"", "`codes`", "{a}", "a:b", "- 1", "+(1)", "1r3", "0o7");

    private static List<Kind> kinds() {
        return List.of(
                new Kind("objects", ".P", List.of(text("cases/office_case3.P"), text("office/object_facts.P")),
                        checked(DeliveryObject::read, o -> {
                            assertTrue(o.id() >= 0, "a negative object id: " + o);
                            assertFalse(o.receiver().isBlank(), "no receiver: " + o);
                        })),
                new Kind("objects", ".csv", List.of(OBJECTS_CSV), checked(DeliveryObject::read, o -> {
                    assertTrue(o.id() >= 0, "a negative object id: " + o);
                })),
                new Kind("persons", ".P", List.of(text("office/person_facts.P")), checked(Person::read, p -> {
                    assertTrue(p.room() >= 0 && p.employmentStart() >= 0, "a negative number: " + p);
                })),
                new Kind("persons", ".csv", List.of(PERSONS_CSV), checked(Person::read, p -> {
                    assertFalse(p.id().isBlank(), "no id: " + p);
                })),
                new Kind("rooms", ".P", List.of(text("office/room_facts.P")), FactsFileFuzzTest::rooms),
                new Kind("rooms", ".csv", List.of("room\n8406\n8408\n8410\n"), FactsFileFuzzTest::rooms),
                new Kind("requests", ".P", List.of(text("cases/hospital_requests.P")), checked(ServiceRequest::read,
                        q -> assertTrue(q.id() >= 0, "a negative request id: " + q))),
                new Kind("requests", ".csv", List.of(REQUESTS_CSV), checked(ServiceRequest::read,
                        q -> assertFalse(q.to().isBlank(), "no destination: " + q))),
                new Kind("users", ".P", List.of(text("hospital/user_facts.P")), checked(HospitalUser::read,
                        u -> assertFalse(u.id().isBlank(), "no id: " + u))));
    }

    private static List<?> rooms(Path file) {
        List<FactsTable.Row> rows = FactsTable.read(file, "room", List.of(new Column("room", Type.INT)));
        rows.forEach(r -> assertEquals(Long.class, r.values().get(0).getClass(), r.toString()));
        return rows;
    }

    /** @return the reader, checking each record it accepts */
    private static <T> Function<Path, List<?>> checked(Function<Path, List<T>> read, java.util.function.Consumer<T> check) {
        return file -> {
            List<T> out = read.apply(file);
            out.forEach(check);
            return out;
        };
    }

    private static String text(String relative) {
        try {
            return Files.readString(PROLOG.resolve(relative));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    private static final String OBJECTS_CSV = """
            id,category,receiver,confidential,urgent
            1,Notes,smith,0,0
            2,"Notes, urgent",ali,no,yes
            3,Mail,kim,false,true
            4,Fax,lee,1,0
            """;
    private static final String PERSONS_CSV = """
            # staff of the 8400 corridor
            id,name,designation,start_date,room,attendance
            ali,A. Ali,Director,200404,8406,Present
            kim,"Kim, B.",Sr. Res. Scientist,200407,8408,Present
            lee,C. Lee,Sr. Res. Scientist,200403,8408,Absent
            """;
    private static final String REQUESTS_CSV = """
            requested_by,id,service,requested_for,from,to
            p02,1,provideInfo,p03,femaleWard,maleWard
            n01,2,deliverMedicine,p02,nursesRoom,femaleWard
            """;
}
