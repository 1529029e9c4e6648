package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import kbh.planner.FactsTable.Row;
import kbh.planner.office.DeliveryObject;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** CSV facts files as spreadsheets and editors write them, read through Commons CSV (no Prolog involved). */
class CsvFactsTest {
    @TempDir
    Path dir;

    private static final String HEADER = "id,category,receiver,confidential,urgent";

    @Test
    void bomCrlfQuotedCommasQuotesAndCommentsAreRead() throws IOException {
        Path f = write("objects.csv", "\uFEFF" + HEADER + "\r\n# a comment\r\n1,\"Mail, big\",kim,0,1\r\n \t \r\n"
                + "% a Prolog-style comment\r\n  # an indented one\r\n2, \"Fax \"\"red\"\"\" ,park,no,yes\r\n");
        List<Row> rows = FactsTable.read(f, "object", DeliveryObject.COLUMNS);
        assertEquals(2, rows.size());
        assertEquals(List.of(1L, "Mail, big", "kim", 0L, 1L), rows.get(0).values());
        assertEquals(List.of(2L, "Fax \"red\"", "park", 0L, 1L), rows.get(1).values());
        assertEquals(f + ":3", rows.get(0).where());
        assertEquals(f + ":7", rows.get(1).where(), "CRLF, blank and comment lines count as lines");
    }

    @Test
    void headerColumnsMayComeInAnyOrderAndCase() throws IOException {
        Path f = write("objects.csv", "Receiver,ID,urgent,category,confidential\nkim,1,1,Mail,0\n");
        assertEquals(List.of(1L, "Mail", "kim", 0L, 1L),
                FactsTable.read(f, "object", DeliveryObject.COLUMNS).get(0).values());
    }

    @Test
    void withoutHeaderTheColumnsAreInArgumentOrder() throws IOException {
        Path f = write("objects.csv", "1,Mail,kim,0,1\n2,Fax,ali,1,0\n");
        List<Row> rows = FactsTable.read(f, "object", DeliveryObject.COLUMNS);
        assertEquals(List.of(2L, "Fax", "ali", 1L, 0L), rows.get(1).values());
        assertEquals(f + ":1", rows.get(0).where());
    }

    @Test
    void aRowWithAColumnMissingIsNamedWithFileAndLine() throws IOException {
        Path f = write("objects.csv", HEADER + "\n1,Mail,kim,0,1\n2,Fax,ali,0\n");
        assertError(f + ":3: expected 5 columns (" + HEADER + "), found 4", f);
    }

    @Test
    void aHeaderThatLacksRepeatsOrMisnamesAColumnIsNamed() throws IOException {
        Path f = write("a.csv", "id,category,receiver,urgent\n1,Mail,kim,1\n");
        assertError(f + ":1: the header has no column confidential (the columns are " + HEADER + ", in any order)", f);
        f = write("b.csv", "id,category,receiver,confid,urgent\n1,Mail,kim,1,0\n");
        assertError(f + ":1: unknown column 'confid' in the header (the columns are " + HEADER + ", in any order)", f);
        f = write("c.csv", "id,id,receiver,confidential,urgent\n");
        assertError(f + ":1: column id is named twice in the header", f);
    }

    @Test
    void binaryContentIsNotUtf8TextAtItsLine() throws IOException {
        Path f = dir.resolve("objects.csv");
        byte[] head = (HEADER + "\n1,Mail,kim,0,1\n").getBytes(StandardCharsets.UTF_8);
        byte[] bytes = new byte[head.length + 4];
        System.arraycopy(head, 0, bytes, 0, head.length);
        bytes[head.length] = (byte) 0x89; // a PNG's first byte: never valid UTF-8 on its own
        bytes[head.length + 1] = 'P';
        Files.write(f, bytes);
        assertError(f + ":3: not UTF-8 text (a binary file, or another encoding?)", f);
    }

    @Test
    void nulBytesAreNotText() throws IOException {
        Path f = write("objects.csv", HEADER + "\n\0\0\0\n");
        assertError(f + ":2: not text: it holds the control character U+0000 (a binary file?)", f);
    }

    @Test
    void anUnclosedQuoteIsNamedAtTheLineItOpens() throws IOException {
        Path f = write("objects.csv", HEADER + "\n1,Mail,kim,0,1\n\n2,\"Fax,ali,0,0\n3,Notes,lee,0,0\n");
        assertError(f + ":4: a quoted cell is not closed, or text follows its closing quote"
                + " (write \"\" for a quote inside quotes)", f);
        f = write("b.csv", HEADER + "\n1,\"Mail\"x,kim,0,1\n");
        assertError(f + ":2: a quoted cell is not closed, or text follows its closing quote"
                + " (write \"\" for a quote inside quotes)", f);
    }

    @Test
    void aCellOverSeveralLinesIsRefusedAtItsFirstLine() throws IOException {
        Path f = write("objects.csv", HEADER + "\n1,\"Mail\r\nbox\",kim,0,1\n");
        assertError(f + ":2: a cell runs over more than one line (a quote not closed?)", f);
    }

    @Test
    void aBadValueNamesColumnFileAndLine() throws IOException {
        Path f = write("objects.csv", HEADER + "\r\n1,Mail,kim,maybe,0\r\n");
        assertError(f + ":2: column confidential must be 1 or 0 (yes/no), got 'maybe'", f);
    }

    private Path write(String name, String text) throws IOException {
        return Files.writeString(dir.resolve(name), text, StandardCharsets.UTF_8);
    }

    private static void assertError(String expected, Path f) {
        FactsFileException e = assertThrows(FactsFileException.class,
                () -> FactsTable.read(f, "object", DeliveryObject.COLUMNS));
        assertEquals(expected, e.getMessage());
    }
}
