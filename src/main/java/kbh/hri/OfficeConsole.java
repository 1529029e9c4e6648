package kbh.hri;

import java.util.List;
import kbh.setting.PolicySetting;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestForm;

/**
 * The office HRI Panel of section 5.2.4: the secretary enters the objects to
 * deliver (category, receiver, confidential, urgent), the KB Planner plans a
 * round, and the robot delivers it while she types; objects entered while
 * the robot is out wait for its next round (the thesis's office plans at the desk).
 * Everything goes through the one Executive Supervisor and its threads.
 */
public final class OfficeConsole extends SupervisorConsole {
    private static final List<String> FIELDS = List.of("CATEGORY", "RECEIVER");
    private static final String EXAMPLE = OfficeWords.EXAMPLE;

    /** The receivers' ids: the people of the setting but who enter requests at the desk. */
    private final List<String> receivers;
    private final PolicySetting setting;
    /** The office's one service, deliverObject, read from the Task-Procedure Base before the threads start. */
    private final String service;

    /** @param es a supervisor of the office setting, not yet activated */
    public OfficeConsole(ConsoleIo io, ExecutiveSupervisor es, PolicySetting setting) {
        super(io, es, es.world());
        this.setting = setting;
        this.receivers = setting.people().keySet().stream().filter(id -> !setting.requesters().contains(id)).toList();
        this.service = setting.services().get(0);
    }

    @Override
    protected String banner() {
        return "Welcome to Knowledge-Based Human-Centered Robot (KBH) object delivery at " + es.setting().title() + " ("
                + world.source().getFileName() + ").";
    }

    @Override
    protected String requestUsage() {
        return OfficeWords.USAGE;
    }

    @Override
    protected void request(List<String> a) {
        if (a.size() < FIELDS.size()) {
            io.println("the request has no " + FIELDS.get(a.size()) + ": say " + requestUsage() + ", e.g. " + EXAMPLE);
            return;
        }
        String known = setting.personId(a.get(1)); // a mistyped id gets its "did you mean" at the door
        String receiverId = known == null ? a.get(1) : known; // an unknown one is the Policy-Base's to name
        OfficeWords.Parsed p = OfficeWords.item(a.get(0), a.subList(2, a.size()));
        if (p.error() != null) {
            io.println(p.error());
            return;
        }
        submit(new RequestForm(user, service, receiverId, p.item()));
    }

    @Override
    protected String accepted(kbh.supervisor.Request r) {
        return OfficeWords.describe(r.item(), r.requestedFor());
    }

    @Override
    protected List<String> helpWords(String command) {
        if (!command.equals("request")) {
            return super.helpWords(command);
        }
        return List.of("CATEGORY: " + String.join(", ", es.setting().categories()),
                "RECEIVER: a person's id, e.g. " + receivers.stream().limit(5).toList() + " (people lists them)",
                "then any of " + String.join(", ", OfficeWords.ATTRIBUTES) + ", e.g. " + EXAMPLE);
    }

    @Override
    protected String placesExample() {
        return "8406, \"Room 8406\"";
    }

    @Override
    protected List<String> candidates(String command, int argIndex) {
        if (!command.equals("request")) {
            return List.of();
        }
        return switch (argIndex) {
            case 0 -> es.setting().categories();
            case 1 -> receivers;
            default -> OfficeWords.ATTRIBUTES;
        };
    }
}
