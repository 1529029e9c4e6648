package kbh.planner;

import java.util.List;

/** A Policy-Base folder that is missing or does not load cleanly: a wiring error, fail fast. */
public final class PolicyLoadException extends RuntimeException {
    private final List<String> errors;

    /**
     * @param message one line naming the problem and the fix
     * @param errors every load error, each naming file and line
     */
    public PolicyLoadException(String message, List<String> errors) {
        super(message);
        this.errors = List.copyOf(errors);
    }

    /** @return every load error, "file:line: message" */
    public List<String> errors() {
        return errors;
    }
}
