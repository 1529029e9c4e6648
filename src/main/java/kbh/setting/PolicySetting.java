package kbh.setting;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.LongFunction;
import kbh.planner.AccessPolicy;
import kbh.planner.ExplanationStep;
import kbh.planner.KBPlanner;
import kbh.planner.PolicyException;
import kbh.planner.SettingFolder;
import kbh.planner.TaskProcedureBase;
import kbh.planner.Terms;
import kbh.service.ChangeLocation;
import kbh.service.ExecutivePlan;
import kbh.service.OutcomeWords;
import kbh.service.Service;
import kbh.service.ServiceProvider;
import kbh.service.TaskOutcome;
import kbh.service.TaskRef;
import kbh.service.TaskResult;
import kbh.service.Visit;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.supervisor.Setting;
import kbh.world.Place;
import kbh.world.WorldModel;
import org.jpl7.Atom;
import org.jpl7.Term;

/**
 * Every setting, as a plug-in of the Executive Supervisor: one class over the one Prolog contract that each
 * Policy-Base folder exports (module {@code setting_contract}: src/main/prolog/README.md, "The setting contract").
 * The hospital, the office and the care home are folders, not classes. Every question carries its requests as
 * arguments, so no question depends on what an earlier one left in the EDB. What stays here is mechanism: the
 * world (which places the robot can reach, typos of their names), the services' Java objects, the timeline's
 * words for what was done.
 */
public final class PolicySetting implements Setting {
    private static final String C = "setting_contract:";

    private final KBPlanner kb;
    private final WorldModel world;
    private final SettingFolder folder;
    private final TaskProcedureBase catalogue;
    private final AccessPolicy access;
    private final Place start;
    private final boolean plansRounds;
    private final OutcomeWords outcomes;
    private final TimelineWords words;
    private final List<String> formFields;
    private final List<String> requesters;
    private final int retryLimit;
    private final List<String> services;
    private final Map<String, String> serviceWords = new LinkedHashMap<>();
    private final Map<String, String> consoleWords;
    private final List<String> categories;
    /** The people as last read (replaced whole when the knowledge changes, so any thread may read them). */
    private volatile People people = new People(Map.of(), Map.of(), Map.of());
    /** Each accepted request's label as request_label/2 said it, for reports made off the planner thread. */
    private final Map<Long, String> labels = new java.util.concurrent.ConcurrentHashMap<>();

    private record People(Map<String, String> names, Map<String, String> shorts, Map<String, String> longs) {
    }

    /**
     * Reads what every thread asks of the setting once, before the supervisor's threads start.
     *
     * @param kb the loaded Policy-Base: its folder's kbh_setting.P names the setting, its setting_contract answers
     * @throws IllegalArgumentException when the Policy-Base's start point is not a place of the world
     */
    public PolicySetting(KBPlanner kb, WorldModel world) {
        this.kb = kb;
        this.world = world;
        this.folder = SettingFolder.read(kb.policyDir());
        kbh.planner.PolicyContract.check(kb, kbh.planner.PolicyContract.forFolder(kb.policyDir()));
        kbh.planner.PolicyContract.check(kb, kbh.planner.PolicyContract.SETTING);
        this.catalogue = new TaskProcedureBase(kb);
        this.access = AccessPolicy.ifPresent(kb);
        this.plansRounds = catalogue.replanning().equals("round");
        this.outcomes = new OutcomeWords(plansRounds);
        this.formFields = Terms.strings(ask("form_fields(F)").get("F"));
        this.requesters = Terms.strings(ask("requesters(R)").get("R"));
        this.retryLimit = readRetryLimit();
        this.services = catalogue.services();
        services.forEach(s -> serviceWords.put(s, catalogue.words(s)));
        this.consoleWords = catalogue.consoleWords();
        this.categories = catalogue.categories();
        this.start = readStart();
        reloadPeople();
        this.words = TimelineWords.of(Terms.text(ask("timeline(T)").get("T")), new TimelineWords.Names() {
            @Override
            public String describeUser(String userId) {
                return PolicySetting.this.describeUser(userId);
            }

            @Override
            public String label(long requestId) {
                return labels.get(requestId);
            }

            @Override
            public String start() {
                return start.name();
            }
        });
    }

    private Map<String, Term> ask(String goal, Term... args) {
        Map<String, Term> r = kb.once(C + goal, args);
        if (r == null) {
            throw new PolicyException("setting_contract:" + goal.replaceAll("\\(.*", "") + " has no answer for "
                    + folder.dir() + " (src/main/prolog/README.md, \"The setting contract\")");
        }
        return r;
    }

    private int readRetryLimit() {
        Term n = ask("retry_limit(N)").get("N");
        if (!n.isInteger() || n.longValue() < 1 || n.longValue() > 1000) {
            throw new PolicyException("setting_contract:retry_limit/1 gave " + n + "; it must be a whole number of"
                    + " attempts from 1 to 1000");
        }
        return n.intValue();
    }

    /** Refused now, not when the robot would set off: the robot must be able to come back. */
    private Place readStart() {
        Map<String, Term> r = ask("start_point(P, W)");
        Term where = r.get("W");
        if (where.hasFunctor("problem", 1)) {
            throw new IllegalArgumentException(Terms.text(where.arg(1)) + " " + world.source().getFileName());
        }
        String name = Terms.text(r.get("P"));
        Place named = world.findPlace(name).orElseThrow(() -> new IllegalArgumentException("the Policy-Base's start"
                + " point (" + name + ") is not a place of the world " + world.source().getFileName()));
        return where.isAtom() && where.name().equals("in_front_of") ? StartPoint.inFrontOf(named, world) : named;
    }

    @Override
    public void reloadPeople() {
        Map<String, String> names = new LinkedHashMap<>();
        Map<String, String> shorts = new LinkedHashMap<>();
        Map<String, String> longs = new LinkedHashMap<>();
        for (Term p : Terms.list(ask("people(P)").get("P"))) {
            String id = Terms.text(p.arg(1));
            names.put(id, Terms.text(p.arg(2)));
            shorts.put(id, Terms.text(p.arg(3)));
            longs.put(id, Terms.text(p.arg(4)));
        }
        people = new People(Map.copyOf(names), Map.copyOf(shorts), java.util.Collections.unmodifiableMap(longs));
    }

    // ---- what every thread reads

    @Override
    public String name() {
        return folder.name();
    }

    @Override
    public String title() {
        return folder.title();
    }

    @Override
    public String contract() {
        return folder.contract().word();
    }

    /** @return what a request names besides its service and whom it is for: [from, to], or [item] */
    public List<String> formFields() {
        return formFields;
    }

    @Override
    public Place startPoint() {
        return start;
    }

    @Override
    public boolean plansRounds() {
        return plansRounds;
    }

    @Override
    public boolean reportsEachService() {
        return words.eachService();
    }

    @Override
    public int retryLimit() {
        return retryLimit;
    }

    @Override
    public String describeUser(String id) {
        return people.shorts().getOrDefault(id, id);
    }

    @Override
    public Map<String, String> people() {
        return people.longs();
    }

    /** @return the id of a person typed by id or by name, any case, or null when nobody is so called */
    public String personId(String key) {
        for (Map.Entry<String, String> e : people.names().entrySet()) {
            if (e.getKey().equalsIgnoreCase(key) || e.getValue().equalsIgnoreCase(key)) {
                return e.getKey();
            }
        }
        return null;
    }

    /** @return who enters requests for others at a desk (the office's secretary), as read at start-up */
    public List<String> requesters() {
        return requesters;
    }

    @Override
    public List<String> services() {
        return services;
    }

    @Override
    public String serviceWords(String service) {
        return serviceWords.getOrDefault(service, service);
    }

    @Override
    public String serviceNamed(String word) {
        for (String s : services) {
            if (s.equalsIgnoreCase(word)) {
                return s;
            }
        }
        for (Map.Entry<String, String> e : consoleWords.entrySet()) {
            if (e.getKey().equalsIgnoreCase(word) && services.contains(e.getValue())) {
                return e.getValue();
            }
        }
        return null;
    }

    @Override
    public String consoleWord(String service) {
        return consoleWords.entrySet().stream().filter(e -> e.getValue().equals(service)).map(Map.Entry::getKey)
                .findFirst().orElse(null);
    }

    /** @return the console's words for services (medicine to deliverMedicine, ...), from the Task-Procedure Base */
    public Map<String, String> consoleWords() {
        return consoleWords;
    }

    @Override
    public List<String> categories() {
        return categories;
    }

    @Override
    public AccessPolicy accessPolicy() {
        return access;
    }

    // ---- planner thread

    @Override
    public Intake intake(RequestForm form, long id, List<Request> outstanding) {
        boolean places = formFields.contains("from") && !blank(form.from()) && !blank(form.to()) && form.item() == null;
        String from = form.from();
        String to = form.to();
        if (places) {
            for (String typed : List.of(from, to)) {
                Place meant = world.findPlace(typed).isPresent() ? null : typoOf(typed);
                if (meant != null) {
                    // A typo: no request is made of it. A word like no place goes on to the Policy-Base, whose
                    // location database says why it is refused.
                    return new Intake(null, "no place '" + kbh.util.Printable.inLine(typed) + "' in "
                            + world.source().getFileName() + "; did you mean " + meant.name() + " (" + meant.label()
                            + ", " + meant.id() + ")?");
                }
            }
            from = placeName(from);
            to = placeName(to);
        }
        Term answer = ask("intake(?, ?, A)", RequestTerms.form(form, id, from, to), RequestTerms.list(outstanding))
                .get("A");
        if (answer.hasFunctor("malformed", 1)) {
            return Intake.malformed(Terms.text(answer.arg(1)));
        }
        if (answer.hasFunctor("refused", 2)) {
            Request asked = new Request(id, form.service(), form.requestedBy(), form.requestedFor(), from, to,
                    form.item());
            return new Intake(asked, Terms.text(answer.arg(1)) + guess(answer.arg(2)));
        }
        if (!answer.hasFunctor("accepted", 1)) {
            throw new PolicyException("setting_contract:intake/3 answered " + answer + "; it must be accepted(Request),"
                    + " refused(Text, Guess) or malformed(Text)");
        }
        Request r = RequestTerms.request(answer.arg(1));
        String why = null;
        if (places) {
            for (String place : List.of(r.from(), r.to())) {
                if (world.findPlace(place).isEmpty()) {
                    // Known to the Policy-Base, absent from the floor: the robot could not go there.
                    why = "the world " + world.source().getFileName() + " has no place '" + place
                            + "', so the robot cannot go there; the world has " + String.join(", ", world.placeNames());
                }
            }
        }
        return new Intake(r, why);
    }

    /** @return " (did you mean Mail?)" for a guess(Typed, Known) one edit from a known word, else "" */
    private static String guess(Term g) {
        if (!g.hasFunctor("guess", 2)) {
            return "";
        }
        String near = kbh.util.Typos.closest(Terms.text(g.arg(1)), Terms.strings(g.arg(2)));
        return near == null ? "" : " (did you mean " + near + "?)";
    }

    /** @return the world's place a word not in the world is a typo of (by name, else by label), or null */
    private Place typoOf(String word) {
        String guess = kbh.util.Typos.closest(word, world.places().stream().map(Place::name).toList());
        if (guess == null) {
            guess = kbh.util.Typos.closest(word, world.places().stream().map(Place::label).toList());
        }
        return guess == null ? null : world.findPlace(guess).orElse(null);
    }

    /** @return the world's name of a place a person typed (its name, id or label), or the text as typed */
    private String placeName(String typed) {
        return world.findPlace(typed).map(Place::name).orElse(typed.trim());
    }

    private static boolean blank(String s) {
        return s == null || s.isBlank();
    }

    @Override
    public Service service(Request r) {
        Term request = RequestTerms.of(r);
        Term answer = ask("request_tasks(?, A)", request).get("A");
        if (answer.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(answer.arg(1)));
        }
        List<ChangeLocation> tasks = new ArrayList<>();
        for (Term t : Terms.list(answer.arg(1))) {
            tasks.add(new ChangeLocation(Terms.text(t.arg(1)), Terms.text(t.arg(2)), RequestTerms.text(t.arg(4))));
        }
        String label = RequestTerms.text(ask("request_label(?, L)", request).get("L"));
        if (label != null) {
            labels.put(r.id(), label);
        }
        return ServiceProvider.make(new Service.Spec(r.id(), r.service(), serviceWords(r.service()), r.requestedBy(),
                r.requestedFor()), catalogue.chain(r.service()), tasks);
    }

    @Override
    public ExecutivePlan plan(List<Request> requests, LongFunction<Service> services) {
        if (requests.isEmpty()) {
            return ExecutivePlan.EMPTY;
        }
        List<Term> done = new ArrayList<>();
        for (Request r : requests) {
            int n = services.apply(r.id()).tasksDone();
            if (n > 0) {
                done.add(new org.jpl7.Compound("done", new Term[] {Terms.integer(r.id()), Terms.integer(n)}));
            }
        }
        Term answer = ask("plan(?, ?, A)", RequestTerms.list(requests),
                org.jpl7.Util.termArrayToList(done.toArray(Term[]::new))).get("A");
        List<Long> ids = requests.stream().map(Request::id).toList();
        if (answer.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(answer.arg(1)));
        }
        if (answer.hasFunctor("refused", 1)) {
            String why = Terms.text(answer.arg(1));
            return new ExecutivePlan(ids, List.of(), why, "refused: " + why);
        }
        List<Long> order = Terms.list(answer.arg(1)).stream().map(Term::longValue).toList();
        List<Visit> visits = new ArrayList<>();
        for (Term v : Terms.list(answer.arg(2))) {
            List<TaskRef> refs = new ArrayList<>();
            for (Term t : Terms.list(v.arg(2))) {
                refs.add(new TaskRef(t.arg(1).longValue(), t.arg(2).intValue(), 1));
            }
            long placeId = v.arg(1).arg(1).longValue();
            TaskRef first = refs.get(0);
            Optional<String> place = placeOf(placeId, services.apply(first.requestId()).tasks().get(first.task()).place());
            if (place.isEmpty()) {
                String why = "the plan needs place '" + placeId + "', which the world " + world.source().getFileName()
                        + " does not have; the robot did not move";
                return new ExecutivePlan(ids, List.of(), why, "refused: " + why);
            }
            visits.add(new Visit(place.get(), refs, false));
        }
        return new ExecutivePlan(order, visits, null, Terms.text(answer.arg(3)));
    }

    /**
     * @return the world's place with the location id the plan gave (the one named as in the task when two places
     *     share an id, as an alias does), or none when the world has no place of that id
     */
    private Optional<String> placeOf(long locationId, String taskPlace) {
        Optional<Place> named = world.findPlace(taskPlace).filter(p -> p.id() == locationId);
        if (named.isPresent()) {
            return Optional.of(named.get().name());
        }
        return locationId > Integer.MAX_VALUE ? Optional.empty() : world.findPlace((int) locationId).map(Place::name);
    }

    @Override
    public List<ExplanationStep> explain(List<Request> requests) {
        List<ExplanationStep> out = new ArrayList<>();
        for (Term s : Terms.list(ask("explanation(?, S)", RequestTerms.list(requests)).get("S"))) {
            out.add(new ExplanationStep(Terms.list(s.arg(1)).stream().map(Term::longValue).toList(),
                    Terms.text(s.arg(2))));
        }
        return out;
    }

    @Override
    public Set<Long> cancellable(String userId, List<Request> outstanding) {
        return Terms.longs(ask("may_cancel(?, ?, Ids)", new Atom(userId), RequestTerms.list(outstanding)).get("Ids"));
    }

    @Override
    public double handOverWait(TaskRef task, Service s, Request r) {
        if (!s.isHandOver(task.task())) {
            return -1;
        }
        Map<String, Term> a = kb.once(C + "handover_wait(?, ?, W)", RequestTerms.of(r), Terms.integer(task.task() + 1L));
        if (a == null) {
            return -1;
        }
        Term w = a.get("W");
        if (!(w.isInteger() || w.isFloat()) || !(w.doubleValue() > 0) || Double.isInfinite(w.doubleValue())) {
            throw new PolicyException("handover_wait/3 gave " + w + " seconds for task " + (task.task() + 1) + " of "
                    + r.service() + "; it must be a number above 0");
        }
        return w.doubleValue();
    }

    @Override
    public List<BreakOffStep> cancellationProcedure(Service s, Request r) {
        List<BreakOffStep> out = new ArrayList<>();
        for (Term t : Terms.list(ask("cancellation(?, ?, S)", RequestTerms.of(r), Terms.integer(s.tasksDone()))
                .get("S"))) {
            if (!t.hasFunctor("step", 3)) {
                throw new PolicyException("the cancellation procedure gave " + t + "; each step must be"
                        + " step(Place, Purpose, Outcome)");
            }
            out.add(new BreakOffStep(Terms.text(t.arg(1)), Terms.text(t.arg(2)), Terms.text(t.arg(3))));
        }
        return out;
    }

    @Override
    public TaskResult arrived(TaskRef task, Visit visit, Service s, Request r, TaskOutcome how, List<Request> round) {
        ChangeLocation t = s.tasks().get(task.task());
        Term way = !how.arrived() ? new org.jpl7.Compound("failed", new Term[] {new Atom(how.detail() == null ? "" : how.detail(), "string")})
                : new Atom(how.unconfirmed(r.id()) ? "unconfirmed" : "arrived");
        Term a = ask("arrival(?, ?, ?, ?, ?, ?, ?, ?, A)", RequestTerms.of(r), Terms.integer(task.task() + 1L),
                Terms.integer(task.attempt()), new Atom(visit.place()), new Atom(t.purpose(), "string"),
                new Atom(String.valueOf(s.isHandOver(task.task()))), way, RequestTerms.list(round)).get("A");
        if (a.hasFunctor("problem", 1)) {
            throw new PolicyException(Terms.text(a.arg(1)));
        }
        if (!a.hasFunctor("result", 5)) {
            throw new PolicyException("setting_contract:arrival/9 answered " + a + "; it must be result(Mechanism,"
                    + " Said, Asked, Event, Reason) or problem(Text)");
        }
        TaskResult.Outcome o = outcomes.of(Terms.text(a.arg(1)), Terms.text(a.arg(2)), Terms.text(a.arg(3)));
        Term e = a.arg(4);
        TaskResult.Event event = e.hasFunctor("event", 2) ? new TaskResult.Event(Terms.text(e.arg(1)),
                Terms.text(e.arg(2))) : null;
        String reason = o == TaskResult.Outcome.DONE ? null : RequestTerms.text(a.arg(5));
        return TaskResult.of(task, o, event, reason);
    }

    // ---- words

    @Override
    public String receivedText(Request r) {
        return words.received(r);
    }

    @Override
    public String legText(int leg, Place place, boolean again, String purposes) {
        return words.leg(leg, place, again, purposes);
    }

    @Override
    public String arrivedText(Place place, double localizationError) {
        return words.arrived(place, localizationError);
    }

    @Override
    public String returningText(Place start) {
        return words.returning(start);
    }

    @Override
    public String backAtStartText(Place start, double localizationError, int done, int rescheduled, int broughtBack) {
        return words.backAtStart(start, localizationError, done, rescheduled, broughtBack);
    }

    @Override
    public String reportLine(RequestManager.Entry e) {
        return words.report(e);
    }

    @Override
    public String toString() {
        return "setting " + name().toLowerCase(Locale.ROOT) + " (" + folder.dir() + ")";
    }
}
