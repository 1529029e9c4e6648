package kbh.supervisor;

import kbh.planner.AccessPolicy;

/**
 * The Executive Supervisor's one door: every front-end (the console, a scenario script, the HTTP API and its web
 * panel, the remote console) hands its requests and robot commands to the supervisor with the acting user, and
 * the door puts each to the Policy-Base's access policy before anything is done. The same action of the same user
 * gets the same decision and the same sentence on every front-end; no front-end holds a check of its own.
 */
public final class Door {
    /**
     * The acting user of a scenario script and of a console where nobody has logged in: the operator at the
     * Executive Supervisor's front-end (the thesis's "scenario-executing user", section 5.3.4), a role of the
     * access policy like any other.
     */
    public static final String OPERATOR = "operator";

    /** Why the door refused: the sentence the person reads, and the name of the access policy's rule that decided. */
    public record Refusal(String sentence, String rule) {
    }

    /**
     * What a robot command did at the door: refused by the access policy, or carried out with its own answer.
     *
     * @param value the command's own answer (a plan, a "why not", a done flag); null when refused
     * @param refusal why the access policy refused it; null when it was carried out
     */
    public record Answer<T>(T value, Refusal refusal) {
        /** @return true when the access policy let the command through */
        public boolean allowed() {
            return refusal == null;
        }
    }

    /** The access policy of the Policy-Base, or null for a folder without one (everything is allowed, as in the thesis). */
    private final AccessPolicy access;

    Door(AccessPolicy access) {
        this.access = access;
    }

    /** @return true when the Policy-Base has an access policy to ask */
    public boolean guarded() {
        return access != null;
    }

    /** @return null when the user may do the command (schedule, start, stop, brake, release, ...), else why not */
    public Refusal command(String user, String command) {
        if (access == null) {
            return null;
        }
        return refusal(user + " may not " + command, access.decide(user, command));
    }

    /**
     * @return the services the user may request, for themselves or for others, in the order given: what every
     *     front-end offers them (a front-end with nobody logged in offers every service)
     */
    public java.util.List<String> offered(String user, java.util.List<String> services) {
        if (access == null || user == null) {
            return services;
        }
        return services.stream().filter(s -> access.decide(user, "request", s, user).allowed()
                || access.decide(user, "request", s, "").allowed()).toList();
    }

    /** @return null when the user may request the service for the person, else why not */
    Refusal request(String user, String service, String forWhom) {
        if (access == null) {
            return null;
        }
        return refusal(user + " may not request " + service + " for " + forWhom,
                access.decide(user, "request", service, forWhom));
    }

    /**
     * @return null when the user may have one more request outstanding (the access policy's max_outstanding/2 for
     *     their role), else why not
     */
    public Refusal quota(String user, long outstanding) {
        if (access == null) {
            return null;
        }
        int max = access.maxOutstanding(user);
        if (max < 0 || outstanding < max) {
            return null;
        }
        AccessPolicy.Decision d = access.overQuota(max);
        return new Refusal(user + " may not request more now: " + d.sentence(), d.rule());
    }

    /** @return null when the user may see (and so confirm or ask about) a request by and for these people */
    Refusal see(String user, Request r) {
        if (access == null) {
            return null;
        }
        return refusal(user + " may not confirm request " + r.id(), access.decide(user, "see", r.requestedBy(),
                r.requestedFor()));
    }

    private static Refusal refusal(String what, AccessPolicy.Decision d) {
        return d.allowed() ? null : new Refusal(what + ": " + d.sentence(), d.rule());
    }
}
