package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import kbh.setting.PolicySetting;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestForm;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The hospital HRI Panel of section 5.3.4: requested by (login), service
 * type, target patient, from and to; the Executive Supervisor's Schedule,
 * Reschedule, Start and Stop Service buttons; the robot runs while people
 * type. The service words and every check of a request are the Policy-Base's.
 */
public final class HospitalConsole extends SupervisorConsole {
    private static final List<String> FIELDS = List.of("SERVICE", "FOR", "FROM", "TO");

    private final PolicySetting setting;
    /** The Task-Procedure Base's console words (medicine to deliverMedicine, ...). */
    private final Map<String, String> words;

    /** @param es a supervisor of the hospital setting, not yet activated */
    public HospitalConsole(ConsoleIo io, ExecutiveSupervisor es, PolicySetting setting, WorldModel world) {
        super(io, es, world);
        this.setting = setting;
        this.words = setting.consoleWords();
    }

    @Override
    protected String banner() {
        return "Welcome to Knowledge-Based Human-Centered Robot (KBH) services at " + es.setting().title() + " ("
                + world.source().getFileName() + ").";
    }

    @Override
    protected String requestUsage() {
        return "request SERVICE FOR FROM TO";
    }

    private String example() {
        String word = words.keySet().stream().findFirst().orElse("SERVICE");
        return "request " + word + " p02 nursesRoom femaleWard";
    }

    @Override
    protected void request(List<String> a) {
        if (a.size() < FIELDS.size()) {
            io.println("the request has no " + FIELDS.get(a.size()) + ": say " + requestUsage() + ", e.g. " + example());
            return;
        }
        if (a.size() > FIELDS.size()) {
            io.println("the request has " + a.size() + " fields, not 4 ('" + a.get(4) + "' is extra): say "
                    + requestUsage() + "; put a name with spaces in quotes, e.g. \"Female Ward\"");
            return;
        }
        // The door checks the words (a mistyped service, person or place gets its "did you mean"), for every
        // front-end alike.
        submit(new RequestForm(user, service(a.get(0)), userId(a.get(1)), a.get(2), a.get(3)));
    }

    @Override
    protected String accepted(kbh.supervisor.Request r) {
        return r.service() + " for " + r.requestedFor() + " from " + r.from() + " to " + r.to();
    }

    @Override
    protected List<String> helpWords(String command) {
        if (!command.equals("request")) {
            return super.helpWords(command);
        }
        List<String> services = new ArrayList<>();
        words.forEach((w, srv) -> services.add(w + " (" + srv + ")"));
        List<String> out = new ArrayList<>(List.of("SERVICE: " + String.join(", ", services)
                + " (the Task-Procedure Base's words)", "FOR: the person served, by id (people lists them)",
                "FROM, TO: two different places, e.g. request " + words.keySet().stream().findFirst().orElse("SERVICE")
                        + " p02 nursesRoom femaleWard"));
        out.addAll(super.helpWords(command));
        return out;
    }

    @Override
    protected List<String> candidates(String command, int argIndex) {
        if (!command.equals("request")) {
            return List.of();
        }
        return switch (argIndex) {
            case 0 -> new ArrayList<>(words.keySet());
            case 1 -> new ArrayList<>(people().keySet());
            case 2, 3 -> world.places().stream().map(Place::name).toList();
            default -> List.of();
        };
    }

    /** @return the service a word names (a console word or the service's own name), or the word as typed */
    private String service(String word) {
        for (Map.Entry<String, String> e : words.entrySet()) {
            if (e.getKey().equalsIgnoreCase(word) || e.getValue().equalsIgnoreCase(word)) {
                return e.getValue();
            }
        }
        return word;
    }

    /** @return the user id of an id or a name, or the text as typed (the Policy-Base names it unknown) */
    private String userId(String key) {
        String id = setting.personId(key);
        return id == null ? key : id;
    }
}
