package kbh.setting.hospital;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.function.LongFunction;
import kbh.planner.HandOverPolicy;
import kbh.planner.PolicyException;
import kbh.planner.TaskProcedureBase;
import kbh.planner.hospital.HospitalPlanner;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServicePlan;
import kbh.planner.hospital.ServiceRequest;
import kbh.service.ChangeLocation;
import kbh.service.ExecutivePlan;
import kbh.service.Service;
import kbh.service.ServiceProvider;
import kbh.service.TaskOutcome;
import kbh.service.TaskRef;
import kbh.service.TaskResult;
import kbh.service.Visit;
import kbh.supervisor.Request;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.setting.CatalogueSetting;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The hospital patient-care setting (section 5.3) as a plug-in of the
 * Executive Supervisor: requests of doctors, nurses and patients, checked and
 * ordered by the hospital Policy-Base (user priority, first come first
 * served), each a service of the Task-Procedure Base whose two tasks go to
 * the location ids of service_plan/1; the robot re-plans at every task
 * boundary.
 */
public final class HospitalSetting extends CatalogueSetting {
    private final HospitalPlanner planner;
    private final TaskProcedureBase catalogue;
    private final WorldModel world;
    /** The user DB as last read (replaced whole when the knowledge changes, so any thread may read it). */
    private volatile Map<String, HospitalUser> users = Map.of();

    /**
     * @param planner the KB Planner of a hospital Policy-Base; its EDB of requests becomes the supervisor's
     * @throws IllegalArgumentException when the Policy-Base's start location is not a place of the world
     */
    public HospitalSetting(HospitalPlanner planner, WorldModel world) {
        super(StartPoint.resolve(planner.startLocation(), world), planner.taskProcedures(), planner.kb());
        this.planner = planner;
        this.catalogue = planner.taskProcedures();
        this.world = world;
        reloadPeople();
        planner.setRequests(List.of()); // the supervisor's requests, not the sample facts, are the dynamic EDB
    }

    @Override
    public void reloadPeople() {
        Map<String, HospitalUser> read = new LinkedHashMap<>();
        planner.users().stream().sorted((a, b) -> a.id().compareTo(b.id())).forEach(u -> read.put(u.id(), u));
        users = java.util.Collections.unmodifiableMap(read);
    }

    @Override
    public boolean reportsEachService() {
        return true;
    }

    @Override
    public String describeUser(String id) {
        HospitalUser u = users.get(id);
        return u == null ? id : u.category() + " " + u.name();
    }

    @Override
    public Map<String, String> people() {
        Map<String, String> out = new LinkedHashMap<>();
        users.values().forEach(u -> out.put(u.id(), u.category() + " " + u.name() + ", " + u.designation()));
        return out;
    }

    /** @return the users of the Policy-Base, by id */
    public Map<String, HospitalUser> users() {
        return Map.copyOf(users);
    }

    @Override
    public Intake intake(RequestForm form, long id, List<Request> outstanding) {
        for (String[] f : new String[][] {{"from", form.from()}, {"to", form.to()}}) {
            if (f[1] == null || f[1].isBlank()) {
                return Intake.malformed("the request has no '" + f[0] + "'");
            }
        }
        if (form.item() != null) {
            return Intake.malformed("a " + name() + " request has no 'item'; it names from and to");
        }
        for (String typed : List.of(form.from(), form.to())) {
            Place meant = world.findPlace(typed).isPresent() ? null : typoOf(typed);
            if (meant != null) {
                // A typo, as the console used to catch it: no request is made of it. A word like no place goes on
                // to the Policy-Base, whose location database says why it is refused.
                return new Intake(null, "no place '" + kbh.util.Printable.inLine(typed) + "' in "
                        + world.source().getFileName() + "; did you mean " + meant.name() + " (" + meant.label() + ", "
                        + meant.id() + ")?");
            }
        }
        Request r = new Request(id, form.service(), form.requestedBy(), form.requestedFor(), placeName(form.from()),
                placeName(form.to()), null);
        // One question, its requests with it (the outstanding ones and this one), not a rewrite of the EDB.
        List<ServiceRequest> trial = new ArrayList<>(edb(outstanding));
        trial.add(edb(r));
        String why = planner.intakeRefusal(trial, id);
        if (why == null) {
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

    @Override
    public Service service(Request r) {
        List<ChangeLocation> tasks = changeLocations(r, catalogue.tasks(r.service(), r.requestedBy(),
                r.requestedFor(), r.from(), r.to()), planner.handOvers(),
                task -> planner.metAtTask(r.service(), task + 1, r.requestedBy(), r.requestedFor()));
        if (tasks.size() != 2) {
            throw new PolicyException("the Task-Procedure Base gives " + tasks.size() + " task(s) for " + r.service()
                    + ", but the hospital's service_plan/1 gives two locations (From, To) per request");
        }
        return ServiceProvider.make(new Service.Spec(r.id(), r.service(), catalogue.words(r.service()),
                r.requestedBy(), r.requestedFor()), catalogue.chain(r.service()), tasks);
    }

    @Override
    public ExecutivePlan plan(List<Request> requests, LongFunction<Service> services) {
        if (requests.isEmpty()) {
            return ExecutivePlan.EMPTY;
        }
        planner.setRequests(edb(requests));
        ServicePlan p = planner.plan();
        if (p.locations().size() != 2 * p.requests().size()) {
            throw new PolicyException("service_plan/1 gave " + p.locations().size() + " location ids for "
                    + p.requests().size() + " requests; it must give From and To of each");
        }
        List<Visit> visits = new ArrayList<>();
        List<String> parts = new ArrayList<>();
        Map<Long, Request> byId = new LinkedHashMap<>();
        requests.forEach(r -> byId.put(r.id(), r));
        for (int i = 0; i < p.requests().size(); i++) {
            long id = p.requests().get(i);
            Service s = services.apply(id);
            for (int k = s.tasksDone(); k < s.tasks().size(); k++) {
                long location = p.locations().get(2 * i + k);
                visits.add(new Visit(placeOf(location, s.tasks().get(k).place()), List.of(new TaskRef(id, k, 1)), false));
            }
            Request r = byId.get(id);
            parts.add("request " + id + " (" + describeUser(r.requestedBy()) + ": " + r.service() + " " + r.from()
                    + " -> " + r.to() + ")");
        }
        return new ExecutivePlan(p.requests(), visits, null, parts.isEmpty() ? "nothing to do" : String.join(", ", parts));
    }

    @Override
    public List<kbh.planner.ExplanationStep> explain(List<Request> requests) {
        planner.setRequests(edb(requests));
        return planner.explanation();
    }

    @Override
    public java.util.Set<Long> cancellable(String userId, List<Request> outstanding) {
        return planner.mayCancel(userId, edb(outstanding));
    }

    @Override
    public double handOverWait(TaskRef task, Service s, Request r) {
        return planner.handOvers().waitSeconds(r.service(), catalogue.taskKind(r.service(), task.task()));
    }

    @Override
    public List<BreakOffStep> cancellationProcedure(Service s, Request r) {
        List<String> done = new ArrayList<>();
        for (int i = 0; i < s.tasksDone(); i++) {
            String kind = catalogue.taskKind(r.service(), i);
            if (kind == null) {
                return List.of(); // a procedure whose tasks have no kinds: the policy cannot tell what is on board
            }
            done.add(kind);
        }
        List<BreakOffStep> out = new ArrayList<>();
        for (HandOverPolicy.Step step : planner.handOvers().cancellationProcedure(r.service(), r.requestedBy(),
                r.requestedFor(), r.from(), r.to(), done)) {
            out.add(new BreakOffStep(step.place(), step.purpose(), step.outcome()));
        }
        return out;
    }

    @Override
    public TaskResult arrived(TaskRef task, Visit visit, Service s, Request r, TaskOutcome how, List<Request> round) {
        ChangeLocation t = s.tasks().get(task.task());
        String missing = how.arrived() ? planner.missingAtTask(r.service(), task.task() + 1, r.requestedBy(),
                r.requestedFor()) : null;
        if (missing != null) {
            // The hospital's attendance: whom the task must find has left, so the task fails where the robot is.
            String why = describeUser(missing) + " is not at " + visit.place() + " (attendance: absent)";
            return TaskResult.of(task, TaskResult.Outcome.FAILED, new TaskResult.Event("not_met", "At "
                    + visit.place() + ": cannot " + t.purpose() + ": " + why), why);
        }
        if (how.arrived() && how.unconfirmed(r.id())) {
            return unconfirmed(task, visit, t, r);
        }
        if (how.arrived()) {
            // Where the robot is: the place of the location id service_plan/1 gave, which the visit went to.
            return TaskResult.of(task, TaskResult.Outcome.DONE, new TaskResult.Event("task", "At " + visit.place() + ": "
                    + t.purpose()), null);
        }
        return TaskResult.of(task, TaskResult.Outcome.FAILED, null, how.detail());
    }

    /** Nobody confirmed the hand-over in time: the Policy-Base's failure action follows. */
    private TaskResult unconfirmed(TaskRef task, Visit visit, ChangeLocation t, Request r) {
        String kind = catalogue.taskKind(r.service(), task.task());
        String said = planner.handOvers().failureAction(r.service(), kind);
        TaskResult.Event event = new TaskResult.Event("handover_failed", "At " + visit.place() + ": nobody confirmed '"
                + t.purpose() + "'; policy says " + said);
        return switch (outcomes().of(said, "handover_failure_action/3")) {
            case DONE -> TaskResult.of(task, TaskResult.Outcome.DONE, event, null);
            // The one vocabulary refuses the mechanisms of rounds here: what is left is giving up.
            default -> TaskResult.of(task, TaskResult.Outcome.FAILED, event, "the hand-over '" + t.purpose()
                    + "' was not confirmed in time (handover_failure_action: " + said + ")");
        };
    }

    @Override
    public String receivedText(Request r) {
        return "Service request " + r.id() + " of " + describeUser(r.requestedBy()) + " received: " + r.service()
                + " for " + r.requestedFor() + " from " + r.from() + " to " + r.to();
    }

    @Override
    public String legText(int leg, Place place, boolean again, String purposes) {
        return "Target location #" + leg + " is " + place.label() + " (" + place.id() + "): " + purposes;
    }

    @Override
    public String arrivedText(Place place, double localizationError) {
        return null;
    }

    @Override
    public String returningText(Place start) {
        return null;
    }

    @Override
    public String backAtStartText(Place start, double localizationError, int done, int rescheduled, int broughtBack) {
        return "Robot back at its start point, " + start.label()
                + String.format(Locale.ROOT, " (localized %.2f m from it)", localizationError);
    }

    @Override
    public String reportLine(RequestManager.Entry e) {
        Request r = e.request();
        return "request " + r.id() + " (" + describeUser(r.requestedBy()) + ": " + r.service() + " for "
                + r.requestedFor() + ", " + r.from() + " -> " + r.to() + "): "
                + e.status().name().toLowerCase(Locale.ROOT) + (e.reason() == null ? "" : " (" + e.reason() + ")");
    }

    /** @return the world's name of a place a person typed (its name, id or label), or the text as typed */
    private String placeName(String typed) {
        return world.findPlace(typed).map(Place::name).orElse(typed.trim());
    }

    /**
     * @return the world's place with the location id service_plan/1 gave (the one named as in the task when two
     *     places share an id, as an alias does), or the id itself, which the robot then cannot find
     */
    private String placeOf(long locationId, String taskPlace) {
        Optional<Place> named = world.findPlace(taskPlace).filter(p -> p.id() == locationId);
        if (named.isPresent()) {
            return named.get().name();
        }
        return world.findPlace((int) locationId).map(Place::name).orElse(String.valueOf(locationId));
    }

    private static ServiceRequest edb(Request r) {
        return new ServiceRequest(r.id(), r.service(), r.requestedBy(), r.requestedFor(), r.from(), r.to());
    }

    private static List<ServiceRequest> edb(List<Request> rs) {
        return rs.stream().map(HospitalSetting::edb).toList();
    }
}
