package kbh.setting.office;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.LongFunction;
import kbh.planner.PolicyException;
import kbh.planner.TaskProcedureBase;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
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
 * The office object-delivery setting (section 5.2) as a plug-in of the
 * Executive Supervisor: each object the secretary enters is a deliverObject
 * service (take it at the desk, hand it over in the receiver's room); the
 * Policy-Base plans the waiting objects (confidential first, urgent by
 * seniority, regular by distance) into the visits of delivery_visits/1, and
 * its execution-time policies say what follows when a receiver is absent.
 */
public final class OfficeSetting extends CatalogueSetting {
    private final OfficePlanner planner;
    private final TaskProcedureBase catalogue;
    private final WorldModel world;
    /** The persons DB as last read (replaced whole when the knowledge changes, so any thread may read it). */
    private volatile Map<String, Person> persons = Map.of();
    private final List<String> requesters;
    /** The Policy-Base's retry_limit/1, read once. */
    private final int retryLimit;
    /** Each accepted object's kind as object_kind/2 said it at intake, for reports made off the planner thread. */
    private final Map<Long, String> kinds = new java.util.concurrent.ConcurrentHashMap<>();

    /**
     * @param planner the KB Planner of an office Policy-Base (its person database as the run should see it)
     * @throws IllegalArgumentException when the Policy-Base's start point is not a place of the world
     */
    public OfficeSetting(OfficePlanner planner, WorldModel world) {
        super(startOf(planner, world), planner.taskProcedures(), planner.kb());
        this.planner = planner;
        this.catalogue = planner.taskProcedures();
        this.world = world;
        reloadPeople();
        this.requesters = planner.requesters();
        this.retryLimit = planner.retryLimit(DEFAULT_RETRY_LIMIT);
        planner.setObjects(List.of()); // the secretary's objects, not the sample facts, are the dynamic EDB
    }

    /** Refused now, not when the first round would set off: the robot must be able to come back. */
    private static Place startOf(OfficePlanner planner, WorldModel world) {
        String name = planner.startPoint();
        return (name == null ? java.util.Optional.<Place>empty() : world.findPlace(name))
                .orElseThrow(() -> new IllegalArgumentException("the Policy-Base's service_start_point (" + name
                        + ") is not a place of the world " + world.source().getFileName()));
    }

    @Override
    public void reloadPeople() {
        Map<String, Person> read = new LinkedHashMap<>();
        planner.persons().forEach(p -> read.put(p.id(), p));
        persons = java.util.Collections.unmodifiableMap(read);
    }

    @Override
    public int retryLimit() {
        return retryLimit;
    }

    @Override
    public boolean reportsEachService() {
        return false; // the round's deliveries are the office's timeline (section 5.2.4)
    }

    @Override
    public String describeUser(String id) {
        Person p = persons.get(id);
        return p == null ? id : p.name();
    }

    @Override
    public Map<String, String> people() {
        Map<String, String> out = new LinkedHashMap<>();
        for (String r : requesters) {
            out.put(r, "the " + r + ", at " + startPoint().name());
        }
        persons.values().forEach(p -> out.put(p.id(), p.name() + ", " + p.designation() + ", room " + p.room() + ", "
                + p.attendance()));
        return out;
    }

    /** @return the person database of the Policy-Base, in its order */
    public List<Person> persons() {
        return List.copyOf(persons.values());
    }

    /** @return who may enter delivery requests (the secretary), as the Policy-Base said at start-up */
    public List<String> requesters() {
        return requesters;
    }

    @Override
    public Intake intake(RequestForm form, long id, List<Request> outstanding) {
        if (form.item() == null || form.item().category() == null || form.item().category().isBlank()) {
            return Intake.malformed("an office request names its object: its category, and whether it is"
                    + " confidential or urgent");
        }
        if (form.from() != null || form.to() != null) {
            return Intake.malformed("an office request has no 'from' or 'to': the robot takes the object at its"
                    + " start point and brings it to the receiver");
        }
        if (!planner.mayRequest(form.requestedBy())) {
            return new Intake(null, form.requestedBy() + " may not request deliveries: only "
                    + String.join(", ", requesters) + " may (delivery_execution_policy:may_request/1)");
        }
        // "mail" typed at a console is the catalogue's Mail: the case is how it was typed, not another category.
        String category = categories().stream().filter(c -> c.equalsIgnoreCase(form.item().category())).findFirst()
                .orElse(form.item().category());
        String unknown = catalogue.categoryRefusal(category);
        if (unknown != null) {
            String guess = kbh.util.Typos.closest(category, categories());
            return new Intake(null, unknown + (guess == null ? "" : " (did you mean " + guess + "?)"));
        }
        Request.Item item = new Request.Item(category, form.item().confidential(), form.item().urgent());
        planner.setObjects(List.of(new DeliveryObject(id, item.category(), form.requestedFor(), item.confidential(),
                item.urgent())));
        String why = planner.refusal(); // an unknown receiver, an urgent one the seniority policy cannot rank
        if (why != null) {
            return new Intake(null, why);
        }
        Person receiver = persons.get(form.requestedFor());
        Request r = new Request(id, form.service(), form.requestedBy(), receiver.id(), startPoint().name(),
                String.valueOf(receiver.room()), item);
        return new Intake(r, null);
    }

    @Override
    public Service service(Request r) {
        planner.setObjects(List.of(edb(r)));
        kinds.put(r.id(), planner.objectKind(r.id()));
        // The office keeps no attendance policy naming whom the robot meets: the receiver, at the hand.
        List<ChangeLocation> tasks = changeLocations(r, planner.objectTasks(r.id()), planner.handOvers(), task -> null);
        return ServiceProvider.make(new Service.Spec(r.id(), r.service(), catalogue.words(r.service()),
                r.requestedBy(), r.requestedFor()), catalogue.chain(r.service()), tasks);
    }

    @Override
    public ExecutivePlan plan(List<Request> requests, LongFunction<Service> services) {
        if (requests.isEmpty()) {
            return ExecutivePlan.EMPTY;
        }
        List<Long> ids = requests.stream().map(Request::id).toList();
        planner.setObjects(edb(requests));
        DeliveryPlan p = planner.plan();
        if (!p.valid()) {
            return new ExecutivePlan(ids, List.of(), p.reason(), "refused: " + p.reason());
        }
        List<Visit> visits = new ArrayList<>();
        List<Long> order = new ArrayList<>();
        for (kbh.planner.office.Visit v : p.visits()) {
            List<TaskRef> tasks = new ArrayList<>();
            for (long id : v.objectIds()) {
                Service s = services.apply(id);
                tasks.add(new TaskRef(id, s.tasks().size() - 1, 1)); // the hand-over in the receiver's room
                order.add(id);
            }
            if (world.findPlace(String.valueOf(v.room())).isEmpty()) {
                String why = "the plan needs room '" + v.room() + "', which the world " + world.source().getFileName()
                        + " does not have; the robot did not move";
                return new ExecutivePlan(ids, List.of(), why, "refused: " + why);
            }
            visits.add(new Visit(String.valueOf(v.room()), tasks, false));
        }
        return new ExecutivePlan(order, visits, null, "visits " + p.visitsText() + "; persons " + p.persons()
                + ", locations " + p.locations());
    }

    @Override
    public List<kbh.planner.ExplanationStep> explain(List<Request> requests) {
        planner.setObjects(edb(requests));
        // The office explains by receiver, not by object: its lines are about no one request.
        return planner.explain().stream().map(kbh.planner.ExplanationStep::line).toList();
    }

    /** The office's explanation speaks of receivers ("B. Kim first: ..."): a request's lines name its receiver. */
    @Override
    public List<String> whyAbout(Request r, List<kbh.planner.ExplanationStep> steps) {
        Person p = persons.get(r.requestedFor());
        return p == null ? List.of() : steps.stream().map(kbh.planner.ExplanationStep::text)
                .filter(l -> l.contains(p.name())).toList();
    }

    @Override
    public java.util.Set<Long> cancellable(String userId, List<Request> outstanding) {
        return planner.mayCancel(userId, edb(outstanding));
    }

    @Override
    public double handOverWait(TaskRef task, Service s, Request r) {
        if (!s.isHandOver(task.task()) || !planner.canReceive(r.requestedFor())) {
            return -1; // an absent receiver is not waited for: the failure action follows on arrival
        }
        return planner.handOvers().waitSeconds(r.service(), catalogue.taskKind(r.service(), task.task()));
    }

    @Override
    public TaskResult arrived(TaskRef task, Visit visit, Service s, Request r, TaskOutcome how, List<Request> round) {
        planner.setObjects(edb(round.isEmpty() ? List.of(r) : round));
        String kind = planner.objectKind(r.id());
        String what = "object " + r.id() + " (" + r.item().category() + ", " + kind + ")";
        if (how.arrived() && !s.isHandOver(task.task())) {
            ChangeLocation t = s.tasks().get(task.task());
            return TaskResult.of(task, TaskResult.Outcome.DONE, new TaskResult.Event("task", "At " + visit.place() + ": "
                    + t.purpose()), null);
        }
        boolean unconfirmed = how.arrived() && how.unconfirmed(r.id());
        if (how.arrived() && !unconfirmed && planner.canReceive(r.requestedFor())) {
            return TaskResult.of(task, TaskResult.Outcome.DONE, new TaskResult.Event("delivered", "Delivered " + what
                    + " to " + r.requestedFor() + (task.attempt() > 1 ? " on attempt " + task.attempt() : "")), null);
        }
        String why = unconfirmed ? r.requestedFor() + " did not confirm the hand-over in time"
                : how.arrived() ? r.requestedFor() + " is not present"
                : "the robot could not reach Room " + r.to() + ": " + how.detail();
        String action = planner.failureAction(kind, task.attempt());
        TaskResult.Event event = new TaskResult.Event("not_delivered", "Could not deliver object " + r.id() + " ("
                + kind + ") to " + r.requestedFor() + ": " + why + "; policy says " + action);
        return switch (outcomes().of(action, "failure_action/3")) {
            case FAILED -> TaskResult.of(task, TaskResult.Outcome.FAILED, event, why + " (" + action + ", attempt "
                    + task.attempt() + ")");
            case RETRY_LATER -> TaskResult.of(task, TaskResult.Outcome.RETRY_LATER, event, why);
            // Thesis 5.2.1: return to the start point, report the failure and re-schedule the service.
            case ABORT_ROUND -> TaskResult.of(task, TaskResult.Outcome.ABORT_ROUND, event, "the " + kind
                    + " delivery of object " + r.id() + " failed");
            case DONE -> TaskResult.of(task, TaskResult.Outcome.DONE, event, null);
        };
    }

    @Override
    public String receivedText(Request r) {
        return null; // the scenario and the console say what the secretary entered
    }

    @Override
    public String legText(int leg, Place place, boolean again, String purposes) {
        return (again ? "Going back to " : "Going to ") + place.label();
    }

    @Override
    public String arrivedText(Place place, double localizationError) {
        return String.format(Locale.ROOT, "Arrived at %s, localized %.2f m from it", place.label(), localizationError);
    }

    @Override
    public String returningText(Place start) {
        return "Returning to the service start point " + start.name();
    }

    @Override
    public String backAtStartText(Place start, double localizationError, int done, int rescheduled, int broughtBack) {
        return "Robot back at " + startPoint().name() + "; reporting: " + done + " delivered"
                + (rescheduled == 0 ? "" : ", " + rescheduled + " re-scheduled")
                + (broughtBack == 0 ? "" : ", " + broughtBack + " withdrawn and brought back");
    }

    @Override
    public String reportLine(RequestManager.Entry e) {
        Request r = e.request();
        String head = "object " + r.id() + " (" + r.item().category() + " for " + r.requestedFor() + ", "
                + kindOf(r) + "): ";
        return head + switch (e.status()) {
            case COMPLETED -> "delivered" + (e.reason() == null ? "" : " " + e.reason());
            case FAILED -> "NOT delivered, " + e.reason();
            case OUTSTANDING -> e.reason() == null ? "waiting for a round" : e.reason();
            default -> e.status().name().toLowerCase(Locale.ROOT) + (e.reason() == null ? "" : " (" + e.reason() + ")");
        };
    }

    private String kindOf(Request r) {
        return kinds.getOrDefault(r.id(), "unplanned");
    }

    private static DeliveryObject edb(Request r) {
        return new DeliveryObject(r.id(), r.item().category(), r.requestedFor(), r.item().confidential(),
                r.item().urgent());
    }

    private static List<DeliveryObject> edb(List<Request> rs) {
        return rs.stream().map(OfficeSetting::edb).toList();
    }
}
