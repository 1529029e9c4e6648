package kbh.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import org.junit.jupiter.api.Test;

/** KBH's JSON output through Jackson: what a person typed survives, and a number that is not finite is null. */
class JsonOutputTest {
    @Test
    void anEventWithQuotesAndControlCharactersReadsBackAsItWasWritten() throws Exception {
        String text = "Dr. \"Who\" said \\ at C:\\ward\n\ttab, NUL \u0000, ESC \u001b[31m red, LS \u2028, é 病";
        String line = JsonOutput.line(new Timeline.Event(83_125, EventKind.REQUEST, text, 7));

        assertFalse(line.contains("\n"), "one line: " + line);
        assertFalse(line.contains("\u001b"), "no raw escape reaches a terminal: " + line);
        JsonNode read = JsonOutput.MAPPER.readTree(line);
        assertEquals(text, read.get("text").asText());
        assertEquals(83.125, read.get("t").asDouble());
        assertEquals("00:01:23", read.get("clock").asText());
        assertEquals(7, read.get("request").asLong());
        assertEquals(List.of("t", "clock", "kind", "request", "text"), names(read));
    }

    @Test
    void anEventAboutNoRequestHasNoRequestField() throws Exception {
        String line = JsonOutput.line(new Timeline.Event(35_000, EventKind.ACTIVATED, "in service", 0));
        assertEquals("{\"t\":35.0,\"clock\":\"00:00:35\",\"kind\":\"activated\",\"text\":\"in service\"}", line);
    }

    @Test
    void decimalsKeepTheirFixedFormAndANumberThatIsNotFiniteIsNull() throws Exception {
        assertEquals("{\"x\":12.3400,\"y\":-0.0000,\"yaw_deg\":-180.0}",
                JsonOutput.line(new JsonPose(12.34, -0.00001, -179.96)));
        String line = JsonOutput.line(new JsonPose(Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY));
        assertEquals("{\"x\":null,\"y\":null,\"yaw_deg\":null}", line);
        assertTrue(JsonOutput.MAPPER.readTree(line).get("x").isNull());
    }

    private static List<String> names(JsonNode node) {
        List<String> names = new java.util.ArrayList<>();
        node.fieldNames().forEachRemaining(names::add);
        return names;
    }
}
