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
import kbh.planner.FormLayout;
import kbh.planner.KBPlanner;
import kbh.planner.PolicyException;
import kbh.planner.SettingContract;
import kbh.planner.SettingFolder;
import kbh.planner.TaskProcedureBase;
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
import kbh.supervisor.TimelineWords;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * Every setting, as a plug-in of the Executive Supervisor: one class over the one Prolog contract that each
 * Policy-Base folder exports (module {@code setting_contract}: src/main/prolog/README.md, "The setting contract").
 * Every setting is a folder, not a class. Every question carries its requests as
 * arguments, so no question depends on what an earlier one left in the EDB. What stays here is mechanism: the
 * world (which places the robot can reach, typos of their names), the services' Java objects, the timeline's
 * words for what was done.
 */
public final class PolicySetting implements Setting {
    private final SettingContract contract;
    /** The plan kept as requests come and go (plan_entries/2), checked against plan/3. */
    private final KeptPlan kept;
    private final KBPlanner kb;
    private final WorldModel world;
    private final SettingFolder folder;
    private final TaskProcedureBase catalogue;
    private final AccessPolicy access;
    private final Place start;
    private final boolean plansRounds;
    private final OutcomeWords outcomes;
    private final TimelineWords words;
    private final FormLayout form;
    private final List<String> requesters;
    private final int retryLimit;
    private final List<String> services;
    private final Map<String, String> serviceWords = new LinkedHashMap<>();
    private final Map<String, String> consoleWords;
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
        this.world = world;
        this.folder = SettingFolder.read(kb.policyDir());
        this.contract = new SettingContract(kb);
        this.kb = kb;
        this.kept = new KeptPlan(contract, kb::knowledgeVersion);
        this.catalogue = new TaskProcedureBase(kb);
        this.access = AccessPolicy.ifPresent(kb);
        this.plansRounds = catalogue.replanning().equals("round");
        this.outcomes = new OutcomeWords(plansRounds);
        this.form = contract.form();
        this.requesters = contract.requesters();
        this.retryLimit = contract.retryLimit();
        this.services = catalogue.services();
        services.forEach(s -> serviceWords.put(s, catalogue.words(s)));
        this.consoleWords = catalogue.consoleWords();
        this.start = readStart();
        reloadPeople();
        this.words = Timelines.of(contract.timeline(), new Timelines.Names() {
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

    /** Refused now, not when the robot would set off: the robot must be able to come back. */
    private Place readStart() {
        SettingContract.Start s;
        try {
            s = contract.start();
        } catch (PolicyException e) {
            throw new IllegalArgumentException(e.getMessage() + " " + world.source().getFileName());
        }
        Place named = world.findPlace(s.place()).orElseThrow(() -> new IllegalArgumentException("the Policy-Base's"
                + " start point (" + s.place() + ") is not a place of the world " + world.source().getFileName()));
        return s.inFrontOf() ? StartPoint.inFrontOf(named, world) : StartPoint.at(named, world);
    }

    @Override
    public void knowledgeChanged() {
        kb.knowledgeChanged();
        reloadPeople();
    }

    private void reloadPeople() {
        Map<String, String> names = new LinkedHashMap<>();
        Map<String, String> shorts = new LinkedHashMap<>();
        Map<String, String> longs = new LinkedHashMap<>();
        for (SettingContract.Person p : contract.people()) {
            names.put(p.id(), p.name());
            shorts.put(p.id(), p.shortText());
            longs.put(p.id(), p.longText());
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

    @Override
    public FormLayout form() {
        return form;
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

    @Override
    public String personId(String key) {
        for (Map.Entry<String, String> e : people.names().entrySet()) {
            if (e.getKey().equalsIgnoreCase(key) || e.getValue().equalsIgnoreCase(key)) {
                return e.getKey();
            }
        }
        return null;
    }

    @Override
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

    @Override
    public AccessPolicy accessPolicy() {
        return access;
    }

    // ---- planner thread

    @Override
    public Intake intake(RequestForm form, long id, List<Request> outstanding) {
        boolean places = this.form.field("from") != null && !blank(form.from()) && !blank(form.to()) && form.item() == null;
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
        SettingContract.Intake answer = contract.intake(new SettingContract.Req(id, form.service(),
                form.requestedBy(), form.requestedFor(), from, to, item(form.item())), reqs(outstanding));
        if (answer.malformed()) {
            return Intake.malformed(answer.refusal());
        }
        if (answer.refusal() != null) {
            String near = answer.guessTyped() == null ? null
                    : kbh.util.Typos.closest(answer.guessTyped(), answer.guessKnown());
            // A typo (one edit from a known word) gets no request, as a mistyped place does; any other refusal
            // is the record of a request the Policy-Base refused.
            Request asked = near == null ? new Request(id, form.service(), form.requestedBy(), form.requestedFor(),
                    from, to, form.item()) : null;
            return new Intake(asked, answer.refusal() + (near == null ? "" : " (did you mean " + near + "?)"));
        }
        Request r = request(answer.accepted());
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
        SettingContract.Req request = req(r);
        List<ChangeLocation> tasks = new ArrayList<>();
        for (SettingContract.Task t : contract.tasks(request)) {
            tasks.add(new ChangeLocation(t.place(), t.purpose(), t.handOverWith()));
        }
        String label = contract.label(request);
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
        Map<Long, Integer> done = new LinkedHashMap<>();
        for (Request r : requests) {
            int n = services.apply(r.id()).tasksDone();
            if (n > 0) {
                done.put(r.id(), n);
            }
        }
        SettingContract.Plan p = kept.plan(reqs(requests), done);
        List<Long> ids = requests.stream().map(Request::id).toList();
        java.util.Set<Long> planned = new java.util.HashSet<>(ids);
        if (p.refusal() != null) {
            return new ExecutivePlan(ids, List.of(), p.refusal(), "refused: " + p.refusal());
        }
        List<Visit> visits = new ArrayList<>();
        for (SettingContract.PlanVisit v : p.visits()) {
            List<TaskRef> refs = new ArrayList<>();
            for (long[] t : v.tasks()) {
                Service s = planned.contains(t[0]) ? services.apply(t[0]) : null;
                if (s == null || t[1] < 0 || t[1] >= s.tasks().size()) {
                    throw new PolicyException("setting_contract:plan/3 gave task " + t[1] + " of request " + t[0]
                            + ", which the requests planned do not have");
                }
                refs.add(new TaskRef(t[0], (int) t[1], 1));
            }
            TaskRef first = refs.get(0);
            Optional<String> place = placeOf(v.placeId(), services.apply(first.requestId()).tasks().get(first.task())
                    .place());
            if (place.isEmpty()) {
                String why = "the plan needs place '" + v.placeId() + "', which the world "
                        + world.source().getFileName() + " does not have; the robot did not move";
                return new ExecutivePlan(ids, List.of(), why, "refused: " + why);
            }
            visits.add(new Visit(place.get(), refs, false));
        }
        return new ExecutivePlan(p.order(), visits, null, p.summary());
    }

    /**
     * @return the world's place with the location id the plan gave (the one named as in the task when two places
     *     share an id, as an alias does), or none when the world has no place of that id
     */
    private Optional<String> placeOf(long locationId, String taskPlace) {
        // A place of the world without an id (id -1) is the task's place by its name alone.
        Optional<Place> named = world.findPlace(taskPlace).filter(p -> p.id() == locationId || p.id() < 0);
        if (named.isPresent()) {
            return Optional.of(named.get().name());
        }
        return locationId > Integer.MAX_VALUE ? Optional.empty() : world.findPlace((int) locationId).map(Place::name);
    }

    @Override
    public List<ExplanationStep> explain(List<Request> requests) {
        return contract.explanation(reqs(requests));
    }

    @Override
    public Set<Long> cancellable(String userId, List<Request> outstanding) {
        return contract.mayCancel(userId, reqs(outstanding));
    }

    @Override
    public double handOverWait(TaskRef task, Service s, Request r) {
        if (!s.isHandOver(task.task())) {
            return -1;
        }
        return contract.handOverWait(req(r), task.task() + 1);
    }

    @Override
    public Cancellation cancellationProcedure(Service s, Request r) {
        SettingContract.Cancellation c = contract.cancellation(req(r), s.tasksDone());
        return new Cancellation(c.steps().stream().map(step -> new BreakOffStep(step.place(), step.purpose(),
                step.outcome())).toList(), c.withTheRound());
    }

    @Override
    public boolean preemptsLeg(Request next, Request current, List<Request> outstanding) {
        return contract.preemptsLeg(req(next), req(current), reqs(outstanding));
    }

    @Override
    public TaskResult arrived(TaskRef task, Visit visit, Service s, Request r, TaskOutcome how, List<Request> round) {
        ChangeLocation t = s.tasks().get(task.task());
        SettingContract.How way = !how.arrived() ? SettingContract.How.FAILED
                : how.unconfirmed(r.id()) ? SettingContract.How.UNCONFIRMED : SettingContract.How.ARRIVED;
        SettingContract.Arrival a = contract.arrival(req(r), task.task() + 1, task.attempt(), visit.place(),
                t.purpose(), s.isHandOver(task.task()), way, how.detail(), reqs(round));
        TaskResult.Outcome o = outcomes.of(a.mechanism(), a.said(), a.asked());
        TaskResult.Event event = a.eventKind() == null ? null : new TaskResult.Event(eventKind(a), a.eventText());
        return TaskResult.of(task, o, event, o == TaskResult.Outcome.DONE ? null : a.reason());
    }

    /** @return the timeline's kind the contract named, which must be one of KBH's */
    private static kbh.util.EventKind eventKind(SettingContract.Arrival a) {
        try {
            return kbh.util.EventKind.of(a.eventKind());
        } catch (IllegalArgumentException e) {
            throw new PolicyException("setting_contract:arrival/9 answered an event of kind '" + a.eventKind()
                    + "': " + e.getMessage());
        }
    }

    private static SettingContract.Req req(Request r) {
        return new SettingContract.Req(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to(),
                item(r.item()));
    }

    private static List<SettingContract.Req> reqs(List<Request> rs) {
        return rs.stream().map(PolicySetting::req).toList();
    }

    private static SettingContract.Item item(Request.Item i) {
        return i == null ? null : new SettingContract.Item(i.category(), i.confidential(), i.urgent());
    }

    private static Request request(SettingContract.Req r) {
        Request.Item item = r.item() == null ? null
                : new Request.Item(r.item().category(), r.item().confidential(), r.item().urgent());
        return new Request(r.id(), r.service(), r.by(), r.forWhom(), r.from(), r.to(), item);
    }

    // ---- words

    @Override
    public TimelineWords words() {
        return words;
    }

    @Override
    public String toString() {
        return "setting " + name().toLowerCase(Locale.ROOT) + " (" + folder.dir() + ")";
    }
}
