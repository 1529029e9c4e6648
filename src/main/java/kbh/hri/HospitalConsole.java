package kbh.hri;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import kbh.planner.hospital.HospitalUser;
import kbh.planner.hospital.ServiceRequest;
import kbh.sim.RobotState;
import kbh.supervisor.EmergencyBrake;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.supervisor.SupervisorState;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The hospital HRI Panel of section 5.3.4: requested by (login), service
 * type, target patient, from and to; the Executive Supervisor's Schedule,
 * Reschedule, Start and Stop Service buttons; the robot runs while people type.
 */
public final class HospitalConsole extends Console {
    /** The HRI Panel's service types, with the words people use for them. */
    private static final Map<String, String> SERVICES = new LinkedHashMap<>();

    static {
        SERVICES.put("guide", "guidePatient");
        SERVICES.put("medicine", "deliverMedicine");
        SERVICES.put("info", "provideInfo");
        SERVICES.put("object", "deliverObject");
    }

    private static final List<String> FIELDS = List.of("SERVICE", "PATIENT", "FROM", "TO");
    private static final String EXAMPLE = "request medicine p02 nursesRoom femaleWard";

    private final ExecutiveSupervisor es;
    private final ProgressLine progress;
    private final Map<String, HospitalUser> users;
    /** Set by the robot controller thread each step it waits at its start; cleared when it sets off. */
    private volatile boolean idleAtStart;

    /** @param es a supervisor not yet activated */
    public HospitalConsole(ConsoleIo io, ExecutiveSupervisor es, WorldModel world) {
        super(io, world);
        this.es = es;
        this.progress = new ProgressLine(es.controller());
        Map<String, HospitalUser> byId = new LinkedHashMap<>();
        es.users().values().stream().sorted((a, b) -> a.id().compareTo(b.id())).forEach(u -> byId.put(u.id(), u));
        this.users = byId;
        es.timeline().onEvent(e -> {
            if (e.kind().equals("leg")) {
                idleAtStart = false;
            }
            progress.eventAt(e.kind(), es.robot());
            printEvent(e);
        });
        es.onIdleAtStart(() -> idleAtStart = true);
    }

    @Override
    protected String banner() {
        return "Welcome to Knowledge-Based Human-Centered Robot (KBH) services at the hospital ("
                + world.source().getFileName() + ").";
    }

    @Override
    protected Map<String, String> people() {
        Map<String, String> out = new LinkedHashMap<>();
        users.values().forEach(u -> out.put(u.id(), u.category() + " " + u.name() + ", " + u.designation()));
        return out;
    }

    @Override
    protected String requestUsage() {
        return "request SERVICE PATIENT FROM TO";
    }

    @Override
    protected void request(List<String> a) {
        if (a.size() < FIELDS.size()) {
            io.println("the request has no " + FIELDS.get(a.size()) + ": say " + requestUsage() + ", e.g. " + EXAMPLE);
            return;
        }
        if (a.size() > FIELDS.size()) {
            io.println("the request has " + a.size() + " fields, not 4 ('" + a.get(4) + "' is extra): say "
                    + requestUsage() + "; put a name with spaces in quotes, e.g. \"Female Ward\"");
            return;
        }
        String service = service(a.get(0));
        if (service == null) {
            io.println("unknown service '" + a.get(0) + "': say guide (guidePatient), medicine (deliverMedicine),"
                    + " info (provideInfo) or object (deliverObject)");
            return;
        }
        HospitalUser patient = user(a.get(1));
        if (patient == null || !patient.category().equals("patient")) {
            io.println((patient == null ? "unknown patient '" + a.get(1) + "'" : a.get(1) + " is a " + patient.category()
                    + ", not a patient") + "; the patients are: " + String.join(", ", patients()));
            return;
        }
        Optional<Place> from = world.findPlace(a.get(2));
        Optional<Place> to = world.findPlace(a.get(3));
        for (int i = 2; i <= 3; i++) {
            if ((i == 2 ? from : to).isEmpty()) {
                io.println("unknown place '" + a.get(i) + "' (" + FIELDS.get(i) + "); the places are: " + placeList());
                return;
            }
        }
        for (ServiceRequest q : es.requests().outstanding()) {
            // Pressing Done twice on the thesis's panel would queue the same service twice; say so instead.
            if (q.service().equals(service) && q.requestedBy().equals(user) && q.requestedFor().equals(patient.id())
                    && q.from().equals(from.get().name()) && q.to().equals(to.get().name())) {
                io.println("you asked for this already: it is request " + q.id() + ", still outstanding"
                        + " (cancel " + q.id() + " withdraws it)");
                return;
            }
        }
        Ack ack = es.submit(new RequestForm(user, service, patient.id(), from.get().name(), to.get().name())).join();
        if (ack.accepted()) {
            io.println("request " + ack.requestId() + " accepted: " + service + " for " + patient.id() + " from "
                    + from.get().label() + " to " + to.get().label()
                    + (es.serviceStarted() ? "" : "; say schedule to see the plan, start to begin"));
        } else {
            io.println("request refused: " + ack.message());
        }
    }

    @Override
    protected void schedule() {
        if (es.requests().outstanding().isEmpty()) {
            io.println("nothing to schedule: no outstanding requests (say " + requestUsage() + ")");
            return;
        }
        es.schedule().join();
    }

    @Override
    protected void reschedule() {
        if (es.requests().outstanding().isEmpty()) {
            io.println("nothing to reschedule: no outstanding requests");
            return;
        }
        es.reschedule().join();
    }

    @Override
    protected void start() {
        if (es.serviceStarted()) {
            io.println("the robot is already in service" + (es.state() == SupervisorState.BRAKED
                    ? " but braked: say release" : ""));
            return;
        }
        es.startService();
        if (es.requests().outstanding().isEmpty()) {
            io.println("started; the robot waits at its start point for requests");
        }
    }

    @Override
    protected EmergencyBrake emergencyBrake() {
        return es;
    }

    @Override
    protected void cancel(long id) {
        if (es.requests().get(id) == null) {
            io.println("there is no request " + id + "; status lists them");
        } else if (es.requests().isOutstanding(id) && !es.mayCancel(who(), id).join()) {
            io.println(who() + " may not withdraw request " + id + " of " + es.describeUser(es.requests().get(id).requestedBy())
                    + ": only the user who made it, a doctor or a nurse may (cancellation policy)");
        } else if (!es.cancel(id, who())) {
            io.println("request " + id + " is not outstanding (" + statusOf(id) + "); nothing to cancel");
        }
    }

    @Override
    protected void why() {
        List<String> lines = es.explain().join();
        if (lines.isEmpty()) {
            io.println("nothing is planned: no outstanding requests");
        }
        lines.forEach(l -> io.println("  " + l));
    }

    @Override
    protected List<String> statusLines() {
        List<String> out = new ArrayList<>();
        RobotState r = es.robot();
        out.add("[" + clock() + "] state " + es.state() + (es.serviceStarted() ? "" : " (service not started)")
                + "; robot " + whereIs(r) + (user == null ? "" : "; logged in: " + user));
        out.add("  doing: " + progress());
        out.add("  plan: " + es.describe(es.currentPlan()));
        kbh.service.Service serving = es.currentService();
        for (RequestManager.Entry e : es.requests().all()) {
            ServiceRequest q = e.request();
            String status = e.status().name().toLowerCase(Locale.ROOT);
            if (serving != null && serving.requestId() == q.id() && e.status() == RequestManager.Status.OUTSTANDING) {
                status = "being served, " + serving.tasksDone() + " of " + serving.tasks().size() + " tasks done";
            }
            out.add(String.format(Locale.ROOT, "  request %d (%s: %s for %s, %s -> %s): %s%s", q.id(),
                    es.describeUser(q.requestedBy()), q.service(), q.requestedFor(), q.from(), q.to(),
                    status, e.reason() == null ? "" : " (" + e.reason() + ")"));
        }
        return out;
    }

    @Override
    protected String progress() {
        String p = progress.describe(es.currentTarget(), es.robot(), es.activity());
        return es.state() == SupervisorState.BRAKED ? "BRAKED (say release): " + p : p;
    }

    @Override
    protected String leftUndone() {
        List<ServiceRequest> left = es.requests().outstanding();
        return left.isEmpty() ? null : "leaving with " + left.size() + " request(s) not served: "
                + String.join(", ", left.stream().map(q -> "request " + q.id() + " (" + q.service() + ")").toList());
    }

    @Override
    protected boolean finished() {
        // Not started with nothing asked for is done too: there is nothing to wait for.
        return es.requests().outstanding().isEmpty() && (idleAtStart || !es.serviceStarted());
    }

    @Override
    protected String waitBlocker() {
        if (es.state() == SupervisorState.BRAKED) {
            return "the robot is braked, so it would wait for ever: say release first";
        }
        if (!es.serviceStarted()) {
            return es.requests().outstanding().isEmpty() ? null
                    : "the service is not started, so nothing would happen: say start first";
        }
        return null;
    }

    @Override
    protected double simSeconds() {
        return es.robot().time();
    }

    @Override
    protected List<String> candidates(String command, int argIndex) {
        if (!command.equals("request")) {
            return List.of();
        }
        return switch (argIndex) {
            case 0 -> new ArrayList<>(SERVICES.keySet());
            case 1 -> users.values().stream().filter(u -> u.category().equals("patient")).map(HospitalUser::id).toList();
            case 2, 3 -> world.places().stream().map(Place::name).toList();
            default -> List.of();
        };
    }

    @Override
    protected void activate() {
        es.activate();
    }

    @Override
    protected void shutdown() {
        es.shutdown();
    }

    private String statusOf(long id) {
        return es.requests().all().stream().filter(e -> e.request().id() == id).findFirst()
                .map(e -> e.status().name().toLowerCase(Locale.ROOT)).orElse("unknown");
    }

    private static String service(String word) {
        for (Map.Entry<String, String> e : SERVICES.entrySet()) {
            if (e.getKey().equalsIgnoreCase(word) || e.getValue().equalsIgnoreCase(word)) {
                return e.getValue();
            }
        }
        return null;
    }

    private HospitalUser user(String key) {
        for (HospitalUser u : users.values()) {
            if (u.id().equalsIgnoreCase(key) || u.name().equalsIgnoreCase(key)) {
                return u;
            }
        }
        return null;
    }

    private List<String> patients() {
        return users.values().stream().filter(u -> u.category().equals("patient"))
                .map(u -> u.id() + " (" + u.name() + ")").toList();
    }
}
