package kbh.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import kbh.controller.NavOutcome;
import kbh.util.JsonOutput;
import kbh.util.JsonPose;
import org.junit.jupiter.api.Test;

/** {@code kbh goto --json}: the documented field order, and valid JSON whatever the leg measured (issue 15, 7). */
class GotoJsonTest {
    @Test
    void aLegThatMeasuredNothingStillPrintsJsonWithNullsNotNaN() throws Exception {
        GotoJson leg = new GotoJson(NavOutcome.BLOCKED, "a \"b\"", "c", 0, 1.005, 1.005, "00:00:01.0", 0,
                Double.POSITIVE_INFINITY, Double.NaN, Double.POSITIVE_INFINITY, new JsonPose(Double.NaN, 1, 0),
                Double.NaN, "stalled");
        String line = JsonOutput.line(leg);

        assertFalse(line.contains("NaN") || line.contains("Infinity"), line);
        JsonNode read = JsonOutput.MAPPER.readTree(line);
        assertTrue(read.get("localizationError").isNull(), line);
        assertTrue(read.get("closestPerson").isNull(), line);
        assertTrue(read.get("finalPose").get("x").isNull(), line);
        assertEquals("a \"b\"", read.get("from").asText());
        assertTrue(line.startsWith("{\"outcome\":\"BLOCKED\",\"from\":\"a \\\"b\\\"\",\"to\":\"c\",\"startTime\":0.00,"
                + "\"endTime\":1.01,\"duration\":1.01,\"clock\":\"00:00:01.0\",\"pathLength\":0.000,"), line);
    }
}
