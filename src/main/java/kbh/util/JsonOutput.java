package kbh.util;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;

/**
 * The one JSON writer of KBH's machine-readable output ({@code --json} of plan, scenario and goto; the
 * server's event stream): records serialise themselves through Jackson, with their own annotations.
 */
public final class JsonOutput {
    /** Shared and thread-safe once built; compact, one object a line. */
    public static final ObjectMapper MAPPER = JsonMapper.builder().build();

    private JsonOutput() {
    }

    /** @return the value as one line of JSON */
    public static String line(Object value) {
        try {
            return MAPPER.writeValueAsString(value);
        } catch (JsonProcessingException e) {
            // Only our own records reach here, and they hold strings, numbers and lists: a wiring bug.
            throw new IllegalStateException("cannot write " + value.getClass().getSimpleName() + " as JSON", e);
        }
    }
}
