package kbh.world;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * One {@code type ( key value ... )} block of a Stage world file after macro expansion:
 * {@code kinds} lists the macro chain from the written type down to the built-in model type
 * (e.g. pioneer2dx, pioneer2dx_base, ..., pioneer_base, position).
 */
public record WorldEntity(List<String> kinds, Map<String, WorldValue> properties,
                          List<WorldEntity> children, String where) {
    public WorldEntity {
        kinds = List.copyOf(kinds);
        properties = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(properties));
        children = List.copyOf(children);
    }

    /** @return the type as written in the file */
    public String type() {
        return kinds.get(0);
    }

    /** @return the built-in type at the end of the macro chain */
    public String baseType() {
        return kinds.get(kinds.size() - 1);
    }

    /** @return whether the written type is, or inherits from, {@code kind} */
    public boolean isA(String kind) {
        return kinds.contains(kind);
    }

    public Optional<WorldValue> get(String key) {
        return Optional.ofNullable(properties.get(key));
    }

    public boolean has(String key) {
        return properties.containsKey(key);
    }

    /** @return the entity's {@code name}, or its type when unnamed */
    public String name() {
        WorldValue v = properties.get("name");
        return v == null ? type() : v.asString();
    }
}
