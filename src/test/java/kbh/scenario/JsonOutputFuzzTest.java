package kbh.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.Visit;
import kbh.sim.RobotState;
import kbh.testing.FuzzBudget;
import kbh.util.JsonOutput;
import kbh.util.Timeline;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AddLifecycleHook;

/**
 * The JSON that {@code --json} prints, fuzzed (issue 15) through the public
 * writers (timeline events, the office and hospital plans, a scenario's JSON
 * lines): whatever text people and policies put in them, each is one line of
 * valid UTF-8 JSON that Jackson reads back to the same strings and numbers.
 */
@AddLifecycleHook(FuzzBudget.class)
class JsonOutputFuzzTest {
    private static final ObjectMapper JSON = new ObjectMapper()
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS);

    @Property(tries = 300)
    void anEventIsOneJsonLineWithItsText(@ForAll long simMillis, @ForAll kbh.util.EventKind kind,
            @ForAll("texts") String text, @ForAll long requestId) throws IOException {
        Timeline.Event e = new Timeline.Event(simMillis, kind, text, requestId);
        JsonNode n = line(JsonOutput.line(e));
        assertEquals(simMillis / 1000.0, n.get("t").doubleValue());
        assertEquals(e.clock(), n.get("clock").textValue());
        assertEquals(kind.word(), n.get("kind").textValue());
        assertEquals(text, n.get("text").textValue());
        if (requestId == 0) {
            assertFalse(n.has("request"), n.toString());
        } else {
            assertEquals(requestId, n.get("request").longValue());
        }
    }

    @Property(tries = 150)
    void anOfficePlanIsOneJsonLineWithItsNames(@ForAll("names") List<String> persons, @ForAll List<Long> rooms,
            @ForAll("names") List<String> notes, @ForAll("texts") String reason) throws IOException {
        List<Visit> visits = new ArrayList<>();
        for (int i = 0; i < rooms.size(); i++) {
            visits.add(new Visit(rooms.get(i), persons.subList(0, Math.min(i, persons.size())), rooms.subList(0, i)));
        }
        JsonNode plan = line(JsonOutput.line(new DeliveryPlan(true, persons, rooms, visits, notes, null, List.of())));
        assertEquals(persons, texts(plan.get("persons")));
        assertEquals(rooms, numbers(plan.get("locations")));
        for (int i = 0; i < visits.size(); i++) {
            JsonNode v = plan.get("visits").get(i);
            assertEquals(visits.get(i).room(), v.get("room").longValue());
            assertEquals(visits.get(i).persons(), texts(v.get("persons")));
            assertEquals(visits.get(i).objectIds(), numbers(v.get("objects")));
        }
        assertEquals(notes, plan.has("notes") ? texts(plan.get("notes")) : List.of());
        JsonNode refused = line(JsonOutput.line(DeliveryPlan.refused(reason, persons)));
        assertEquals(reason, refused.get("reason").textValue());
        assertEquals(persons, texts(refused.get("confidential_receivers")));
        assertFalse(refused.get("valid").booleanValue());
    }

    @Property(tries = 100)
    void aHospitalPlanIsOneJsonLineWithItsRefusals(@ForAll List<Long> requests, @ForAll List<Long> locations,
            @ForAll("names") List<String> refused) throws IOException {
        JsonNode plan = line(JsonOutput.line(new ServicePlan(requests, locations, refused)));
        assertEquals(requests, numbers(plan.get("requests")));
        assertEquals(locations, numbers(plan.get("locations")));
        assertEquals(refused.isEmpty(), plan.get("valid").booleanValue());
        assertEquals(refused, plan.has("refused") ? texts(plan.get("refused")) : List.of());
    }

    @Property(tries = 60)
    void aScenarioTraceIsJsonLines(@ForAll("names") List<String> texts, @ForAll("names") List<String> report,
            @ForAll boolean completed) throws IOException {
        List<Timeline.Event> events = new ArrayList<>();
        for (int i = 0; i < texts.size(); i++) {
            events.add(new Timeline.Event(i * 1_500L, kbh.util.EventKind.values()[i % kbh.util.EventKind.values().length],
                    texts.get(i), i));
        }
        ScenarioResult r = new ScenarioResult("title", events, report, List.of(), null,
                new RobotState(-3.25, 1e-9, Math.PI, 0, 0, 12.5), completed, false);
        String[] lines = ScenarioText.jsonLines(r).split("\n", -1);
        assertEquals(events.size() + 2, lines.length, "one line an event, one for the report, and the final line end");
        for (int i = 0; i < events.size(); i++) {
            assertEquals(texts.get(i), line(lines[i]).get("text").textValue());
        }
        JsonNode last = line(lines[events.size()]);
        assertEquals(report, texts(last.get("report")));
        assertEquals(completed, last.get("completed").booleanValue());
        assertEquals(-3.25, last.get("final_pose").get("x").doubleValue());
        assertEquals("", lines[events.size() + 1]);
    }

    /** @return the JSON read back from its UTF-8 bytes, as stdout carries it, after checking it is one line */
    private static JsonNode line(String json) throws IOException {
        assertFalse(json.contains("\n") || json.contains("\r"), "more than one line: " + json);
        assertTrue(json.startsWith("{") && json.endsWith("}"), json);
        return JSON.readTree(json.getBytes(StandardCharsets.UTF_8));
    }

    private static List<String> texts(JsonNode array) {
        List<String> out = new ArrayList<>();
        array.forEach(n -> out.add(n.textValue()));
        return out;
    }

    private static List<Long> numbers(JsonNode array) {
        List<Long> out = new ArrayList<>();
        array.forEach(n -> out.add(n.longValue()));
        return out;
    }

    /**
     * Any Unicode text, control characters, quotes, backslashes, line separators and characters beyond U+FFFF
     * included; lone surrogates are left out, as no reader of KBH's inputs produces them (files and lines are
     * decoded from UTF-8).
     */
    @Provide
    Arbitrary<String> texts() {
        Arbitrary<String> any = Arbitraries.integers().between(0, 0x10FFFF)
                .filter(c -> c < 0xD800 || c > 0xDFFF).list().ofMaxSize(40)
                .map(cs -> cs.stream().collect(StringBuilder::new, StringBuilder::appendCodePoint, StringBuilder::append)
                        .toString());
        Arbitrary<String> tricky = Arbitraries.of("\"", "\\", "\\u0000", "\u0000", "\n", "\r\n", "\t", "\u001b[2J",
                "\u007f", "\u2028", "\u2029", "\ud83e\udd16", "</script>", "{\"a\":1}", "", "null")
                .list().ofMaxSize(6).map(l -> String.join("", l));
        return Arbitraries.oneOf(any, tricky);
    }

    @Provide
    Arbitrary<List<String>> names() {
        return texts().list().ofMaxSize(8);
    }
}
