package kbh.hri;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.Person;
import kbh.service.MissionResult;
import kbh.supervisor.EmergencyBrake;
import kbh.supervisor.OfficeSupervisor;
import kbh.supervisor.SupervisorState;
import kbh.supervisor.Timeline;

/**
 * The office HRI Panel of section 5.2.4: the secretary enters the objects to
 * deliver (category, receiver, confidential, urgent), the KB Planner plans a
 * round, and the robot delivers it while she types; objects entered while
 * the robot is out wait for its next round (the thesis's office plans at the desk).
 * Everything goes through the office's Executive Supervisor and its threads.
 */
public final class OfficeConsole extends Console {
    private static final String SECRETARY = "secretary";
    private static final List<String> FIELDS = List.of("CATEGORY", "RECEIVER");
    private static final String EXAMPLE = "request Mail kim urgent";

    private final OfficeSupervisor es;
    private final List<Person> persons;
    private final ProgressLine progress;
    private final String startPoint;
    private long nextId = 1;

    public OfficeConsole(ConsoleIo io, OfficeSupervisor es) {
        super(io, es.controller().sim().model());
        this.es = es;
        this.persons = es.persons();
        this.progress = new ProgressLine(es.controller());
        this.startPoint = es.startPoint();
        es.timeline().onEvent(e -> {
            progress.eventAt(e.kind(), es.robot());
            printEvent(e);
        });
    }

    @Override
    protected String banner() {
        return "Welcome to Knowledge-Based Human-Centered Robot (KBH) object delivery at the office ("
                + world.source().getFileName() + ").";
    }

    @Override
    protected Map<String, String> people() {
        Map<String, String> out = new LinkedHashMap<>();
        out.put(SECRETARY, "the secretary, at " + startPoint);
        for (Person p : persons) {
            out.put(p.id(), p.name() + ", " + p.designation() + ", room " + p.room() + ", " + p.attendance());
        }
        return out;
    }

    @Override
    protected String requestUsage() {
        return "request CATEGORY RECEIVER [confidential] [urgent]";
    }

    @Override
    protected void request(List<String> a) {
        if (a.size() < FIELDS.size()) {
            io.println("the request has no " + FIELDS.get(a.size()) + ": say " + requestUsage() + ", e.g. " + EXAMPLE);
            return;
        }
        Person receiver = person(a.get(1));
        if (receiver == null) {
            io.println("unknown receiver '" + a.get(1) + "'; the person database has: " + String.join(", ",
                    persons.stream().map(p -> p.id() + " (" + p.name() + ")").toList()));
            return;
        }
        boolean confidential = false;
        boolean urgent = false;
        List<String> words = a.subList(2, a.size());
        for (int i = 0; i < words.size(); i++) {
            String w = words.get(i).toLowerCase(Locale.ROOT);
            // The thesis's HRI Panel asks "confidential? yes/no": a yes or no may follow the word.
            Boolean answer = i + 1 < words.size() ? yesNo(words.get(i + 1)) : null;
            boolean value = answer == null || answer;
            if (answer != null) {
                i++;
            }
            switch (w) {
                case "confidential", "conf", "c" -> confidential = value;
                case "urgent", "u" -> urgent = value;
                case "regular", "r" -> { }
                default -> {
                    io.println("unknown word '" + words.get(i) + "' after the receiver: say confidential, urgent or"
                            + " regular (each may be followed by yes or no), e.g. " + EXAMPLE);
                    return;
                }
            }
        }
        DeliveryObject o = new DeliveryObject(nextId++, a.get(0), receiver.id(), confidential, urgent);
        int waiting = es.request(o).join();
        io.println("object " + o.id() + " (" + describe(o) + ") added; " + waiting + " waiting"
                + (es.roundUnderWay() ? " for the robot's next round (it is out now)" : ": say schedule to plan them"));
    }

    @Override
    protected void schedule() {
        if (es.roundUnderWay()) {
            io.println("the robot is out on a round; the office robot plans at the desk: schedule again when it is"
                    + " back (wait)");
            return;
        }
        if (es.waiting().isEmpty()) {
            io.println("nothing to schedule: no objects waiting (say " + requestUsage() + ")");
            return;
        }
        DeliveryPlan plan = es.schedule().join();
        for (String l : plan.thesisText().split("\n")) {
            io.println("  " + l);
        }
        if (!plan.valid()) {
            io.println("the objects stay waiting: cancel ID takes one out (status lists them)");
        }
    }

    @Override
    protected void reschedule() {
        schedule();
    }

    @Override
    protected void start() {
        if (es.roundUnderWay()) {
            io.println("the robot is already out on a round");
            return;
        }
        if (es.waiting().isEmpty()) {
            io.println("nothing to deliver: say " + requestUsage() + " first");
            return;
        }
        if (!es.planned()) {
            io.println("planning the waiting objects first:");
            schedule();
        }
        if (!es.currentPlan().valid()) {
            io.println("not started: the plan is refused");
            return;
        }
        List<DeliveryObject> objects = es.waiting();
        timeline().add(now(), "start", "Start Service: the robot sets off with " + objects.size() + " object(s)");
        if (es.startRound(this::roundDone).isEmpty()) {
            io.println("not started: the objects changed meanwhile; say start again");
        }
    }

    /** On the robot controller thread: the report of a round, and what waits for the next one. */
    private void roundDone(MissionResult result) {
        for (String line : result.report()) {
            io.event("  " + line);
        }
        if (!result.rescheduled().isEmpty()) {
            // Re-scheduled objects wait for the next round: nothing accepted is dropped.
            io.event("  " + result.rescheduled().size() + " object(s) wait for the next round: say "
                    + (es.state() == SupervisorState.BRAKED ? "release, then start again" : "start to send them out"
                    + " again (status lists them)"));
        }
    }

    private static Boolean yesNo(String w) {
        return switch (w.toLowerCase(Locale.ROOT)) {
            case "yes", "y", "1", "true" -> Boolean.TRUE;
            case "no", "n", "0", "false" -> Boolean.FALSE;
            default -> null;
        };
    }

    @Override
    protected String placesExample() {
        return "8406, \"Room 8406\"";
    }

    @Override
    protected EmergencyBrake emergencyBrake() {
        return es;
    }

    @Override
    protected void cancel(long id) {
        DeliveryObject o = es.cancel(id).join();
        if (o != null) {
            io.println("object " + id + " (" + describe(o) + ") cancelled; " + es.waiting().size() + " waiting");
            return;
        }
        boolean out = es.roundObjects().stream().anyMatch(r -> r.id() == id);
        io.println(out ? "object " + id + " is on the robot's round already: a round under way is not changed"
                + " (brake stops the robot)" : "there is no object " + id + " waiting; status lists them");
    }

    @Override
    protected void why() {
        if (!es.roundUnderWay() && es.waiting().isEmpty()) {
            io.println("nothing is planned: no objects waiting");
            return;
        }
        for (String l : es.explain().join()) {
            io.println("  " + l);
        }
    }

    @Override
    protected List<String> statusLines() {
        List<String> out = new ArrayList<>();
        out.add("[" + clock() + "] state " + es.state() + "; robot " + whereIs(es.robot())
                + (user == null ? "" : "; logged in: " + user));
        out.add("  doing: " + progress());
        DeliveryPlan plan = es.currentPlan();
        if (plan != null) {
            out.add("  plan: persons " + plan.persons() + ", locations " + plan.locations()
                    + (plan.valid() ? "" : " (refused: " + plan.reason() + ")"));
        }
        es.roundObjects().forEach(o -> out.add("  on the round: object " + o.id() + " (" + describe(o) + ")"));
        es.waiting().forEach(o -> out.add("  waiting: object " + o.id() + " (" + describe(o) + ")"));
        return out;
    }

    @Override
    protected String progress() {
        String p = progress.describe(es.currentTarget(), es.robot(), es.activity());
        return es.state() == SupervisorState.BRAKED ? "BRAKED (say release): " + p : p;
    }

    @Override
    protected String leftUndone() {
        int out = es.roundObjects().size();
        int waiting = es.waiting().size();
        if (out == 0 && waiting == 0) {
            return null;
        }
        return "leaving with " + (out > 0 ? out + " object(s) on a round under way" : "")
                + (out > 0 && waiting > 0 ? " and " : "")
                + (waiting == 0 ? "" : waiting + " object(s) never sent");
    }

    @Override
    protected boolean finished() {
        return !es.roundUnderWay() && es.waiting().isEmpty();
    }

    @Override
    protected String waitBlocker() {
        if (es.state() == SupervisorState.BRAKED) {
            return "the robot is braked, so it would wait for ever: say release first";
        }
        if (!es.roundUnderWay() && !es.waiting().isEmpty()) {
            return es.waiting().size() + " object(s) wait but the robot is not out: say start first";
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
            case 0 -> List.of("Notes", "Mail", "Fax", "Parcel");
            case 1 -> persons.stream().map(Person::id).toList();
            default -> List.of("confidential", "urgent", "regular");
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

    private Person person(String key) {
        for (Person p : persons) {
            if (p.id().equalsIgnoreCase(key) || p.name().equalsIgnoreCase(key)) {
                return p;
            }
        }
        return null;
    }

    private static String describe(DeliveryObject o) {
        String kind = o.confidential() ? "confidential" : o.urgent() ? "urgent" : "regular";
        if (o.confidential() && o.urgent()) {
            kind = "confidential, urgent";
        }
        return o.category() + " for " + o.receiver() + ", " + kind;
    }

    private Timeline timeline() {
        return es.timeline();
    }

    private long now() {
        return Math.round(es.robot().time() * 1000);
    }
}
