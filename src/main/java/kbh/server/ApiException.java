package kbh.server;

/**
 * A request to the API that cannot be carried out: the HTTP status and the
 * one sentence the client reads; for an access refusal, the rule that refused.
 */
public final class ApiException extends RuntimeException {
    private final int status;
    private final String rule;

    public ApiException(int status, String message) {
        this(status, message, null);
    }

    public ApiException(int status, String message, String rule) {
        super(message);
        this.status = status;
        this.rule = rule;
    }

    /** @return the HTTP status */
    public int status() {
        return status;
    }

    /** @return the Policy-Base rule that refused, or null */
    public String rule() {
        return rule;
    }
}
