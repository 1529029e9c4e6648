package kbh.planner;

import java.util.List;
import java.util.Map;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * The access levels of the Policy-Base (module {@code access_policy}): a
 * user's role, and whether they may do an action, decided by the first of the
 * module's named rules that applies. Java keeps no list of who may do what:
 * a knowledge-base administrator edits {@code access_policy.P}.
 */
public final class AccessPolicy {
    /**
     * What the policy decided.
     *
     * @param allowed true when the user may
     * @param rule the name of the rule that decided, e.g. "patients_ask_for_themselves"
     * @param text for a refusal, the sentence the user reads; null when allowed
     */
    public record Decision(boolean allowed, String rule, String text) {
        /** @return "rule access_policy:R: TEXT", the refusal as the user reads it */
        public String sentence() {
            return text + " (rule access_policy:" + rule + ")";
        }
    }

    private final KBPlanner kb;

    /**
     * @param kb a loaded Policy-Base
     * @throws PolicyLoadException when it has no access_policy module (exit 2: the folder is incomplete)
     */
    public AccessPolicy(KBPlanner kb) {
        this.kb = kb;
        if (!kb.holds("current_predicate(access_policy:access/4)")) {
            throw new PolicyLoadException("the Policy-Base in " + kb.policyDir() + " has no access_policy.P (module"
                    + " access_policy with access/4): kbh serve needs it to decide who may do what", java.util.List.of());
        }
        checkPublicEvents();
    }

    /**
     * Every kind public_event/1 names must be a kind of the timeline's events: a misspelt or renamed kind would
     * silently change who sees what, so it is a load error naming its clause.
     */
    private void checkPublicEvents() {
        if (!kb.holds("current_predicate(access_policy:public_event/1)")) {
            return;
        }
        Map<String, Term> r = kb.once("findall(K-F-L, ( clause(access_policy:public_event(K), true, Ref),"
                + " ( clause_property(Ref, file(F)) -> true ; F = unknown ), ( clause_property(Ref, line_count(L)) -> true"
                + " ; L = 0 ) ), Ks)");
        for (Term t : Terms.list(r.get("Ks"))) {
            Term kind = t.arg(1).arg(1);
            String word = kind.isAtom() ? kind.name() : kind.toString();
            try {
                kbh.util.EventKind.of(word);
            } catch (IllegalArgumentException e) {
                String where = Terms.text(t.arg(1).arg(2)) + ":" + Terms.text(t.arg(2));
                throw new PolicyLoadException(where + ": public_event(" + word + ") names " + e.getMessage()
                        .replaceFirst("^no event kind '[^']*'", "no kind of the timeline's events"), List.of());
            }
        }
    }

    /**
     * @return the access policy of a Policy-Base, or null when the folder has none (a folder written before
     *     issue 22, or a KBA's experiment: the one door then lets every action through, as the thesis's system did)
     */
    public static AccessPolicy ifPresent(KBPlanner kb) {
        return kb.holds("current_predicate(access_policy:access/4)") ? new AccessPolicy(kb) : null;
    }

    /** @return the user's role (doctor, nurse, patient, secretary, staff, manager...), or null for nobody known */
    public String role(String user) {
        Map<String, Term> r = kb.once("access_policy:role(?, R)", Terms.atom(user));
        return r == null ? null : Terms.text(r.get("R"));
    }

    /** @return every user id the policy gives a role (role/2), sorted: who could log in */
    public List<String> users() {
        Map<String, Term> r = kb.once("findall(U, access_policy:role(U, _), Us0), sort(Us0, Us)");
        return r == null ? List.of() : Terms.strings(r.get("Us"));
    }

    /** @return whether the user may do an action without arguments (brake, start, see_plan, manage_users...) */
    public Decision decide(String user, String action) {
        return decide(user, Terms.atom(action));
    }

    /** @return whether the user may do an action with arguments, e.g. ("request", "deliverMedicine", "p02") */
    public Decision decide(String user, String action, String... args) {
        Term[] a = new Term[args.length];
        for (int i = 0; i < args.length; i++) {
            a[i] = Terms.atom(args[i]);
        }
        return decide(user, new Compound(action, a));
    }

    /**
     * @return the most requests the user's role may have outstanding at once (access_policy:max_outstanding/2), or
     *     -1 when the policy sets no limit for it (or a folder's policy has no such facts)
     */
    public int maxOutstanding(String user) {
        Map<String, Term> r = kb.once("current_predicate(access_policy:max_outstanding/2),"
                + " access_policy:role(?, Role), access_policy:max_outstanding(Role, N), integer(N)", Terms.atom(user));
        return r == null ? -1 : r.get("N").intValue();
    }

    /** @return the policy's refusal of a request past the user's limit of n outstanding ones */
    public Decision overQuota(int n) {
        Term quota = new Compound("quota", new Term[] {new org.jpl7.Integer(n)});
        Map<String, Term> r = kb.once("access_policy:refusal_text(max_outstanding, ?, T)", quota);
        String text = r == null ? "you have " + n + " requests waiting to be served, as many as you may have at once"
                : Terms.text(r.get("T"));
        return new Decision(false, "max_outstanding", text);
    }

    /**
     * Which of many requests a user may see, in one question (a panel's list of N requests costs one goal, not N).
     *
     * @param byFor each request's requester and whom it is for
     * @return for each, in order, whether access/4 allows see(By, For)
     */
    public List<Boolean> maySee(String user, List<String[]> byFor) {
        Term pairs = org.jpl7.Util.termArrayToList(byFor.stream().map(p -> (Term) new Compound("see",
                new Term[] {Terms.atom(p[0]), Terms.atom(p[1])})).toArray(Term[]::new));
        // The first rule that applies decides (access/4's first answer), a deny rule before an allow one included.
        Map<String, Term> r = kb.once("findall(A, ( member(S, ?), ( access_policy:access(?, S, D, _), D == allow"
                + " -> A = 1 ; A = 0 ) ), As)", pairs, Terms.atom(user));
        List<Boolean> out = new java.util.ArrayList<>();
        for (Term a : Terms.list(r.get("As"))) {
            out.add(a.intValue() == 1);
        }
        return out;
    }

    private Decision decide(String user, Term action) {
        Map<String, Term> r = kb.once("access_policy:access(?, ?, D, R),"
                + " ( D == allow -> T = \"\" ; access_policy:refusal_text(R, ?, T) -> true ; T = \"refused\" )",
                Terms.atom(user), action, action);
        if (r == null) {
            throw new PolicyException("access_policy:access/4 failed for " + user + " and " + action
                    + "; it must always decide (allow or deny)");
        }
        boolean allowed = Terms.text(r.get("D")).equals("allow");
        return new Decision(allowed, Terms.text(r.get("R")), allowed ? null : Terms.text(r.get("T")));
    }
}
