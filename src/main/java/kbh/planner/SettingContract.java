package kbh.planner;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.jpl7.Atom;
import org.jpl7.Compound;
import org.jpl7.Term;

/**
 * The one contract every Policy-Base folder exports, module {@code setting_contract}
 * (src/main/prolog/README.md, "The setting contract"), as typed questions. Every question that is about requests
 * carries them as arguments: nothing is left in the EDB between two questions, so each costs what its own requests
 * cost. The answers are plain records; no JPL term leaves the KB Planner.
 */
public final class SettingContract {
    private static final String C = "setting_contract:";
    private static final Atom NONE = new Atom("none");

    private final KBPlanner kb;
    /** The request list of the last question, kept on Prolog's side. */
    private final RequestMirror mirror;

    /**
     * @param kb a loaded Policy-Base
     * @throws PolicyLoadException when the folder lacks a predicate of its planning contract or of this one
     */
    public SettingContract(KBPlanner kb) {
        this.kb = kb;
        this.mirror = new RequestMirror(kb);
        PolicyContract.check(kb, PolicyContract.forFolder(kb.policyDir()));
        PolicyContract.check(kb, PolicyContract.SETTING);
        // The folder's sample requests are nobody's: a policy asked outside a question's own requests sees none.
        ask("clear_requests");
    }

    /** @return the loaded Policy-Base */
    public KBPlanner kb() {
        return kb;
    }

    // ---- the records of the contract

    /** An object carried, as the contract's item(Category, Confidential, Urgent). */
    public record Item(String category, boolean confidential, boolean urgent) {
    }

    /** A request as the contract's request(Id, Service, By, For, From, To, Item); from, to, item may be null. */
    public record Req(long id, String service, String by, String forWhom, String from, String to, Item item) {
    }

    /** Where the robot starts: a place's name, and whether it stands in front of it (else at it). */
    public record Start(String place, boolean inFrontOf) {
    }

    /** Someone who may use the HRI Panel. */
    public record Person(String id, String name, String shortText, String longText) {
    }

    /**
     * What intake made of a form: the request (accepted), or a refusal; a malformed form has a field the setting
     * does not take or lacks one.
     *
     * @param guessTyped for a refusal the door may answer with "did you mean": the word typed, else null
     * @param guessKnown the words it may have meant
     */
    public record Intake(Req accepted, String refusal, boolean malformed, String guessTyped, List<String> guessKnown) {
    }

    /** A task of a request: its place, what the robot does there, its kind (or null), with whom things change hands. */
    public record Task(String place, String purpose, String kind, String handOverWith) {
    }

    /** A visit of a plan: the place's location id, and the tasks done there as (request id, task index). */
    public record PlanVisit(long placeId, List<long[]> tasks) {
    }

    /** A plan: the requests in order, the visits, the plan in the timeline's words; or the Policy-Base's refusal. */
    public record Plan(List<Long> order, List<PlanVisit> visits, String summary, String refusal) {
    }

    /**
     * A request's place in a plan kept as requests come and go (plan_entries/2): the plan of any set of entries is
     * them in the order of their keys (integers compared in turn), their visits in that order, the parts joined.
     */
    public record PlanEntry(long id, List<Long> key, List<PlanVisit> visits, String part) {
    }

    /**
     * What became of a task on arrival.
     *
     * @param mechanism done, give_up, retry_later or abort_round (lib/kbh_outcomes.pl)
     * @param said the policy's word
     * @param asked the predicate that said it, for messages
     * @param eventKind the timeline's kind, or null for no line
     * @param reason why the task failed, or null
     */
    public record Arrival(String mechanism, String said, String asked, String eventKind, String eventText,
            String reason) {
    }

    /**
     * One step of a cancellation procedure: go to a place, then say what became of the person or the goods.
     *
     * @param place a location name
     * @param purpose said when the robot sets off, e.g. "take p03 to nursesRoom, where a nurse looks after them"
     * @param outcome said on arrival, e.g. "p03 is left in the care of the nurses in nursesRoom"
     */
    public record Step(String place, String purpose, String outcome) {
    }

    /** How the robot got to a task's place. */
    public enum How {
        ARRIVED, UNCONFIRMED, FAILED
    }

    // ---- what is read once

    /** @return where the robot starts and returns */
    public Start start() {
        Map<String, Term> r = ask("start_point(P, W)");
        Term where = r.get("W");
        if (where.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(where.arg(1)));
        }
        return new Start(Terms.text(r.get("P")), where.isAtom() && where.name().equals("in_front_of"));
    }

    /** @return the request form, as every front-end draws it */
    public FormLayout form() {
        return FormLayout.of(ask("form(F)").get("F"));
    }

    /** @return services or rounds: what the timeline says */
    public String timeline() {
        return Terms.text(ask("timeline(T)").get("T"));
    }

    /** @return how many times one task is tried at most, from 1 to 1000 */
    public int retryLimit() {
        Term n = ask("retry_limit(N)").get("N");
        if (!n.isInteger() || n.longValue() < 1 || n.longValue() > 1000) {
            throw new PolicyException("setting_contract:retry_limit/1 gave " + n + "; it must be a whole number of"
                    + " attempts from 1 to 1000");
        }
        return n.intValue();
    }

    /** @return who enters requests for others at a desk */
    public List<String> requesters() {
        return Terms.strings(ask("requesters(R)").get("R"));
    }

    /** @return everyone who may use the HRI Panel, in the contract's order */
    public List<Person> people() {
        List<Person> out = new ArrayList<>();
        for (Term p : Terms.list(ask("people(P)").get("P"))) {
            out.add(new Person(Terms.text(p.arg(1)), Terms.text(p.arg(2)), Terms.text(p.arg(3)), Terms.text(p.arg(4))));
        }
        return out;
    }

    // ---- questions with their requests

    /**
     * @param form the form as a request (id given; fields not given null)
     * @param outstanding the requests taken in before
     */
    public Intake intake(Req form, List<Req> outstanding) {
        Term t = term(form);
        Term f = new Compound("form", args(t));
        Term a = askAbout(outstanding, "intake(?, _Rs, A)", f).get("A");
        if (a.hasFunctor("malformed", 1)) {
            return new Intake(null, Terms.text(a.arg(1)), true, null, List.of());
        }
        if (a.hasFunctor("refused", 2)) {
            Term g = a.arg(2);
            boolean guess = g.hasFunctor("guess", 2);
            return new Intake(null, Terms.text(a.arg(1)), false, guess ? Terms.text(g.arg(1)) : null,
                    guess ? Terms.strings(g.arg(2)) : List.of());
        }
        if (!a.hasFunctor("accepted", 1)) {
            throw new PolicyException("setting_contract:intake/3 answered " + a + "; it must be accepted(Request),"
                    + " refused(Text, Guess) or malformed(Text)");
        }
        return new Intake(req(a.arg(1)), null, false, null, List.of());
    }

    /** @return the tasks of a request, each with whom things change hands there */
    public List<Task> tasks(Req r) {
        Term a = ask("request_tasks(?, A)", term(r)).get("A");
        if (a.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(a.arg(1)));
        }
        List<Task> out = new ArrayList<>();
        for (Term t : Terms.list(a.arg(1))) {
            out.add(new Task(Terms.text(t.arg(1)), Terms.text(t.arg(2)), text(t.arg(3)), text(t.arg(4))));
        }
        return out;
    }

    /** @return what the reports call a request besides its service (the office's object kind), or null */
    public String label(Req r) {
        return text(ask("request_label(?, L)", term(r)).get("L"));
    }

    /**
     * @param done for requests under way, how many of their tasks are done
     * @return the plan of the requests, or the Policy-Base's refusal of it
     */
    public Plan plan(List<Req> requests, Map<Long, Integer> done) {
        List<Term> d = new ArrayList<>();
        done.forEach((id, n) -> d.add(new Compound("done", new Term[] {Terms.integer(id), Terms.integer(n)})));
        Term a = askAbout(requests, "plan(_Rs, ?, A)", org.jpl7.Util.termArrayToList(d.toArray(Term[]::new))).get("A");
        if (a.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(a.arg(1)));
        }
        if (a.hasFunctor("refused", 1)) {
            return new Plan(List.of(), List.of(), null, Terms.text(a.arg(1)));
        }
        if (!a.hasFunctor("plan", 3)) {
            throw new PolicyException("setting_contract:plan/3 answered " + a + "; it must be plan(Order, Visits,"
                    + " Summary), refused(Text) or problem(Text)");
        }
        try {
            return new Plan(Terms.list(a.arg(1)).stream().map(Term::longValue).toList(), visits(a.arg(2), "plan/3"),
                    Terms.text(a.arg(3)), null);
        } catch (org.jpl7.JPLException e) {
            // a term of another type where a number or a list belongs (JPL's "not an integer", ...)
            throw new PolicyException("setting_contract:plan/3 answered " + a + ", which is not a plan: "
                    + e.getMessage());
        }
    }

    /**
     * @return each request's place in a plan kept as requests come and go, in one question for all of them; null
     *     where the folder's plan has no such order (plan_entries/2 answers none), so that every change is planned
     *     whole
     */
    public List<PlanEntry> planEntries(List<Req> requests) {
        if (!keepsPlanEntries()) {
            return null;
        }
        // The few requests not planned yet: sent as they are, so the outstanding ones stay kept on Prolog's side.
        Term a = ask("plan_entries(?, A)", list(requests)).get("A");
        if (a.hasFunctor("none", 0)) {
            return null;
        }
        if (a.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(a.arg(1)));
        }
        if (!a.hasFunctor("entries", 1)) {
            throw new PolicyException("setting_contract:plan_entries/2 answered " + a + "; it must be"
                    + " entries(Entries), none or problem(Text)");
        }
        try {
            List<PlanEntry> out = new ArrayList<>();
            for (Term e : Terms.list(a.arg(1))) {
                if (!e.hasFunctor("entry", 4)) {
                    throw new PolicyException("setting_contract:plan_entries/2 gave " + e + "; each must be"
                            + " entry(Id, Key, Visits, Part), Key a list of integers");
                }
                out.add(new PlanEntry(e.arg(1).longValue(), Terms.list(e.arg(2)).stream().map(Term::longValue)
                        .toList(), visits(e.arg(3), "plan_entries/2"), Terms.text(e.arg(4))));
            }
            return out;
        } catch (org.jpl7.JPLException e) {
            throw new PolicyException("setting_contract:plan_entries/2 answered " + a + ", which is not a list of"
                    + " entries: " + e.getMessage());
        }
    }

    /** @return whether the folder's contract answers plan_entries/2 (the office's plans rounds and does not) */
    private boolean keepsPlanEntries() {
        if (keepsEntries == null) {
            keepsEntries = kb.holds("current_predicate(setting_contract:plan_entries/2)");
        }
        return keepsEntries;
    }

    private Boolean keepsEntries;

    private static List<PlanVisit> visits(Term list, String predicate) {
        List<PlanVisit> visits = new ArrayList<>();
        for (Term v : Terms.list(list)) {
            if (!v.hasFunctor("visit", 2) || !v.arg(1).hasFunctor("place_id", 1)) {
                throw badVisit(v, predicate);
            }
            List<long[]> tasks = new ArrayList<>();
            for (Term t : Terms.list(v.arg(2))) {
                tasks.add(new long[] {t.arg(1).longValue(), t.arg(2).longValue()});
            }
            if (tasks.isEmpty()) {
                throw badVisit(v, predicate);
            }
            visits.add(new PlanVisit(v.arg(1).arg(1).longValue(), tasks));
        }
        return visits;
    }

    private static PolicyException badVisit(Term v, String predicate) {
        return new PolicyException("setting_contract:" + predicate + " gave the visit " + v + "; each must be"
                + " visit(place_id(Id), [task(RequestId, TaskIndex), ...]) with at least one task");
    }

    /** @return the Policy-Base's explanation of the plan of the requests, each step with the requests it is about */
    public List<ExplanationStep> explanation(List<Req> requests) {
        List<ExplanationStep> out = new ArrayList<>();
        for (Term s : Terms.list(askAbout(requests, "explanation(_Rs, S)").get("S"))) {
            out.add(new ExplanationStep(Terms.list(s.arg(1)).stream().map(Term::longValue).toList(),
                    Terms.text(s.arg(2))));
        }
        return out;
    }

    /** @return which of the requests the user may withdraw, in one question */
    public Set<Long> mayCancel(String user, List<Req> requests) {
        return Terms.longs(askAbout(requests, "may_cancel(?, _Rs, Ids)", new Atom(user)).get("Ids"));
    }

    /**
     * @param taskNo the task's number, from 1
     * @param detail for a task the robot could not reach, what happened
     * @param round the requests of the round under way (none outside rounds)
     */
    public Arrival arrival(Req r, int taskNo, int attempt, String at, String purpose, boolean handOver, How how,
            String detail, List<Req> round) {
        Term way = how == How.FAILED ? new Compound("failed", new Term[] {string(detail == null ? "" : detail)})
                : new Atom(how == How.UNCONFIRMED ? "unconfirmed" : "arrived");
        Term a = askAbout(round, "arrival(?, ?, ?, ?, ?, ?, ?, _Rs, A)", term(r), Terms.integer(taskNo),
                Terms.integer(attempt), new Atom(at), string(purpose), new Atom(String.valueOf(handOver)), way)
                .get("A");
        if (a.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(a.arg(1)));
        }
        if (!a.hasFunctor("result", 5)) {
            throw new PolicyException("setting_contract:arrival/9 answered " + a + "; it must be result(Mechanism,"
                    + " Said, Asked, Event, Reason) or problem(Text)");
        }
        Term e = a.arg(4);
        boolean event = e.hasFunctor("event", 2);
        return new Arrival(Terms.text(a.arg(1)), Terms.text(a.arg(2)), Terms.text(a.arg(3)),
                event ? Terms.text(e.arg(1)) : null, event ? Terms.text(e.arg(2)) : null, text(a.arg(5)));
    }

    /** @return whether the new request may stop the leg the robot drives for the current one (preempts_leg/3) */
    public boolean preemptsLeg(Req next, Req current, List<Req> outstanding) {
        return mirror.once(C + "preempts_leg(?, ?, _Rs)", outstanding, term(next), term(current)) != null;
    }

    /** @return the seconds the robot waits at a hand-over task for its confirmation, or -1 for no wait */
    public double handOverWait(Req r, int taskNo) {
        Map<String, Term> a = kb.once(C + "handover_wait(?, ?, W)", term(r), Terms.integer(taskNo));
        if (a == null) {
            return -1;
        }
        Term w = a.get("W");
        if (!(w.isInteger() || w.isFloat()) || !(w.doubleValue() > 0) || Double.isInfinite(w.doubleValue())) {
            throw new PolicyException("handover_wait/3 gave " + w + " seconds for task " + taskNo + " of "
                    + r.service() + "; it must be a number above 0");
        }
        return w.doubleValue();
    }

    /**
     * What the robot does with what it carries for a request broken off after these tasks.
     *
     * @param steps places to drive to before the next visit, and what becomes of the goods there
     * @param withTheRound true when what is on board rides back to the start with the round instead
     */
    public record Cancellation(List<Step> steps, boolean withTheRound) {
    }

    /** @return the cancellation procedure of a request broken off after these tasks */
    public Cancellation cancellation(Req r, int tasksDone) {
        Term a = ask("cancellation(?, ?, S)", term(r), Terms.integer(tasksDone)).get("S");
        if (a.isAtom() && a.name().equals("with_the_round")) {
            return new Cancellation(List.of(), true);
        }
        if (!a.isListNil() && !a.isListPair()) {
            throw new PolicyException("the cancellation procedure gave " + a + "; it must be a list of"
                    + " step(Place, Purpose, Outcome) or with_the_round");
        }
        List<Step> out = new ArrayList<>();
        for (Term t : Terms.list(a)) {
            if (!t.hasFunctor("step", 3)) {
                throw new PolicyException("the cancellation procedure gave " + t + "; each step must be"
                        + " step(Place, Purpose, Outcome)");
            }
            out.add(new Step(Terms.text(t.arg(1)), Terms.text(t.arg(2)), Terms.text(t.arg(3))));
        }
        return new Cancellation(out, false);
    }

    // ---- terms

    /** Asks a question about requests: {@code _Rs} in the goal is their list, which may travel in part. */
    private Map<String, Term> askAbout(List<Req> about, String goal, Term... args) {
        return answered(goal, mirror.once(C + goal, about, args));
    }

    private Map<String, Term> ask(String goal, Term... args) {
        return answered(goal, kb.once(C + goal, args));
    }

    private Map<String, Term> answered(String goal, Map<String, Term> r) {
        if (r == null) {
            throw new PolicyException("setting_contract:" + goal.replaceAll("\\(.*", "") + " has no answer for "
                    + kb.policyDir() + " (src/main/prolog/README.md, \"The setting contract\")");
        }
        return r;
    }

    /** @return the request term every contract question takes: request(Id, Service, By, For, From, To, Item) */
    static Term term(Req r) {
        return new Compound("request", args(r));
    }

    private static Term[] args(Req r) {
        return new Term[] {Terms.integer(r.id()), atom(r.service()), atom(r.by()), atom(r.forWhom()), atom(r.from()),
            atom(r.to()), item(r.item())};
    }

    /** The arguments of a request term, for a form of the same fields. */
    private static Term[] args(Term request) {
        Term[] out = new Term[7];
        for (int i = 0; i < 7; i++) {
            out[i] = request.arg(i + 1);
        }
        return out;
    }

    static Term list(List<Req> rs) {
        return org.jpl7.Util.termArrayToList(rs.stream().map(SettingContract::term).toArray(Term[]::new));
    }

    private static Req req(Term t) {
        Term item = t.arg(7);
        Item it = item.hasFunctor("item", 3) ? new Item(Terms.text(item.arg(1)), item.arg(2).name().equals("true"),
                item.arg(3).name().equals("true")) : null;
        return new Req(t.arg(1).longValue(), Terms.text(t.arg(2)), Terms.text(t.arg(3)), text(t.arg(4)),
                text(t.arg(5)), text(t.arg(6)), it);
    }

    private static String text(Term t) {
        return t.isAtom() && t.name().equals("none") ? null : Terms.text(t);
    }

    private static Term atom(String s) {
        return s == null || s.isBlank() ? NONE : new Atom(s);
    }

    private static Term string(String s) {
        return new Atom(s, "string");
    }

    private static Term item(Item i) {
        if (i == null) {
            return NONE;
        }
        return new Compound("item", new Term[] {new Atom(i.category() == null ? "" : i.category()),
            new Atom(String.valueOf(i.confidential())), new Atom(String.valueOf(i.urgent()))});
    }
}
