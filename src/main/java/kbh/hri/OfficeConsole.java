package kbh.hri;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import kbh.controller.Controller;
import kbh.planner.KBPlanner;
import kbh.planner.Terms;
import kbh.planner.office.DeliveryObject;
import kbh.planner.office.DeliveryPlan;
import kbh.planner.office.OfficePlanner;
import kbh.planner.office.Person;
import kbh.service.MissionResult;
import kbh.service.OfficeDeliveryMission;
import kbh.supervisor.Timeline;
import kbh.world.WorldModel;

/**
 * The office HRI Panel of section 5.2.4: the secretary enters the objects to
 * deliver (category, receiver, confidential, urgent), the KB Planner plans a
 * round, and the robot delivers it while she types; objects entered while
 * the robot is out wait for its next round (the thesis's office plans at the desk).
 */
public final class OfficeConsole extends Console {
    private static final String SECRETARY = "secretary";
    private static final List<String> FIELDS = List.of("CATEGORY", "RECEIVER");
    private static final String EXAMPLE = "request Mail kim urgent";

    private final KBPlanner kb;
    private final OfficePlanner planner;
    private final List<Person> persons;
    private final Controller controller;
    private final Timeline timeline;
    private final OfficeRobotThread robot;
    private final ProgressLine progress;
    private final String startPoint;
    /** Objects entered and not yet sent on a round; only the console thread touches it. */
    /** Objects not yet sent out; the robot thread puts re-scheduled ones back, hence thread-safe. */
    private final List<DeliveryObject> waiting = new java.util.concurrent.CopyOnWriteArrayList<>();
    private List<DeliveryObject> planned = List.of();
    private DeliveryPlan plan;
    private long nextId = 1;
    private volatile OfficeDeliveryMission mission;
    private volatile List<DeliveryObject> round = List.of();

    public OfficeConsole(ConsoleIo io, KBPlanner kb, Controller controller, Timeline timeline) {
        super(io, controller.sim().model());
        this.kb = kb;
        this.planner = new OfficePlanner(kb);
        this.persons = planner.persons();
        this.controller = controller;
        this.timeline = timeline;
        this.robot = new OfficeRobotThread(controller);
        this.progress = new ProgressLine(controller);
        var s = kb.once("delivery_execution_policy:service_start_point(S)");
        this.startPoint = s == null ? "the start point" : Terms.text(s.get("S"));
        planner.setObjects(List.of()); // the secretary's objects, not the sample facts, are the dynamic EDB
        timeline.onEvent(e -> {
            progress.eventAt(e.kind(), controller.sim().robotState());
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
        waiting.add(o);
        io.println("object " + o.id() + " (" + describe(o) + ") added; " + waiting.size() + " waiting"
                + (robot.busy() ? " for the robot's next round (it is out now)" : ": say schedule to plan them"));
    }

    @Override
    protected void schedule() {
        if (robot.busy()) {
            io.println("the robot is out on a round; the office robot plans at the desk: schedule again when it is"
                    + " back (wait)");
            return;
        }
        if (waiting.isEmpty()) {
            io.println("nothing to schedule: no objects waiting (say " + requestUsage() + ")");
            return;
        }
        planner.setObjects(waiting);
        planned = List.copyOf(waiting);
        plan = planner.plan();
        timeline.add(now(), plan.valid() ? "plan" : "refused", plan.valid()
                ? "Plan: persons " + plan.persons() + ", locations " + plan.locations()
                : "Request refused: " + plan.reason());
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
        if (robot.busy()) {
            io.println("the robot is already out on a round");
            return;
        }
        if (waiting.isEmpty()) {
            io.println("nothing to deliver: say " + requestUsage() + " first");
            return;
        }
        if (plan == null || !planned.equals(waiting)) {
            io.println("planning the waiting objects first:");
            schedule();
        }
        if (!plan.valid()) {
            io.println("not started: the plan is refused");
            return;
        }
        DeliveryPlan go = plan;
        List<DeliveryObject> objects = List.copyOf(waiting);
        waiting.clear();
        plan = null;
        round = objects;
        OfficeDeliveryMission m = new OfficeDeliveryMission(kb, controller, world, timeline);
        mission = m;
        robot.submit(() -> {
            try {
                timeline.add(now(), "start", "Start Service: the robot sets off with " + objects.size() + " object(s)");
                MissionResult result = m.run(objects);
                for (String line : result.report()) {
                    io.event("  " + line);
                }
                if (!result.rescheduled().isEmpty()) {
                    // Re-scheduled objects wait for the next round: nothing accepted is dropped.
                    waitingAgain(result.rescheduled());
                    io.event("  " + result.rescheduled().size() + " object(s) wait for the next round: say start when"
                            + " the receivers are back");
                }
            } catch (RuntimeException e) {
                controller.emergencyStop();
                timeline.add(now(), "fault", "Robot stopped: " + e.getMessage() + " (say release, then start again)");
                waitingAgain(objects);
            } finally {
                mission = null;
                round = List.of();
            }
        });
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

    /** Puts objects of an aborted round back at the head of the waiting list. */
    private void waitingAgain(List<DeliveryObject> objects) {
        waiting.addAll(0, objects);
    }

    @Override
    protected void brake(String reason) {
        if (controller.isEmergencyStopped()) {
            io.println("the robot is already braked: say release to let it go on");
            return;
        }
        controller.emergencyStop();
        timeline.add(now(), "braked", "Emergency brake: " + reason);
    }

    @Override
    protected void release() {
        if (!controller.isEmergencyStopped()) {
            io.println("the robot is not braked");
            return;
        }
        controller.release();
        timeline.add(now(), "released", "Brake released: asked by " + who());
    }

    @Override
    protected void cancel(long id) {
        for (DeliveryObject o : waiting) {
            if (o.id() == id) {
                waiting.remove(o);
                plan = null;
                io.println("object " + id + " (" + describe(o) + ") cancelled; " + waiting.size() + " waiting");
                return;
            }
        }
        boolean out = round.stream().anyMatch(o -> o.id() == id);
        io.println(out ? "object " + id + " is on the robot's round already: a round under way is not changed"
                + " (brake stops the robot)" : "there is no object " + id + " waiting; status lists them");
    }

    @Override
    protected void why() {
        if (!robot.busy()) {
            if (waiting.isEmpty()) {
                io.println("nothing is planned: no objects waiting");
                return;
            }
            planner.setObjects(waiting);
        }
        // While the robot is out, the EDB holds its round: the explanation is of the round under way.
        var r = kb.once("explain_plan:explain_plan(L)");
        for (String l : r == null ? List.<String>of() : Terms.strings(r.get("L"))) {
            io.println("  " + l);
        }
    }

    @Override
    protected List<String> statusLines() {
        List<String> out = new ArrayList<>();
        String state = controller.isEmergencyStopped() ? "BRAKED" : robot.busy() ? "DELIVERING" : "AT THE DESK";
        out.add("[" + clock() + "] state " + state + "; robot " + whereIs(controller.sim().robotState())
                + (user == null ? "" : "; logged in: " + user));
        out.add("  doing: " + progress());
        if (plan != null) {
            out.add("  plan: persons " + plan.persons() + ", locations " + plan.locations()
                    + (plan.valid() ? "" : " (refused: " + plan.reason() + ")"));
        }
        round.forEach(o -> out.add("  on the round: object " + o.id() + " (" + describe(o) + ")"));
        waiting.forEach(o -> out.add("  waiting: object " + o.id() + " (" + describe(o) + ")"));
        return out;
    }

    @Override
    protected String progress() {
        OfficeDeliveryMission m = mission;
        String braked = controller.isEmergencyStopped() ? "BRAKED (say release): " : "";
        if (m == null) {
            return braked + "at " + startPoint + ", waiting for requests";
        }
        String activity = m.target() != null && m.target().name().equals(startPoint) ? "returning" : "delivering";
        return braked + progress.describe(m.target(), controller.sim().robotState(), activity);
    }

    @Override
    protected String leftUndone() {
        int out = round.size();
        if (out == 0 && waiting.isEmpty()) {
            return null;
        }
        return "leaving with " + (out > 0 ? out + " object(s) on a round under way" : "")
                + (out > 0 && !waiting.isEmpty() ? " and " : "")
                + (waiting.isEmpty() ? "" : waiting.size() + " object(s) never sent");
    }

    @Override
    protected boolean finished() {
        return !robot.busy() && waiting.isEmpty();
    }

    @Override
    protected String waitBlocker() {
        if (controller.isEmergencyStopped()) {
            return "the robot is braked, so it would wait for ever: say release first";
        }
        if (!robot.busy() && !waiting.isEmpty()) {
            return waiting.size() + " object(s) wait but the robot is not out: say start first";
        }
        return null;
    }

    @Override
    protected double simSeconds() {
        return controller.sim().time();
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
        robot.start();
        timeline.add(now(), "activated", "Office robot ready at " + startPoint + "; simulator initialized");
    }

    @Override
    protected void shutdown() {
        robot.shutdown();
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

    private long now() {
        return Math.round(controller.sim().time() * 1000);
    }
}
