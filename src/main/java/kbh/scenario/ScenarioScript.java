package kbh.scenario;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import kbh.planner.SettingFolder;
import kbh.util.LineWords;
import kbh.util.Timeline;
import kbh.world.PersonSpec;

/**
 * A scenario file (format in worlds/README.md, "Scenario files"): which
 * world and Policy-Base, the actions people take at simulated times, who is
 * absent, and who walks where. Line based, {@code #} comments.
 */
public final class ScenarioScript {
    /** The commands a user other than the operator may give in a scenario: 'at T start by p02'. */
    static final java.util.Set<String> BY_USER = java.util.Set.of("schedule", "reschedule", "start", "stop");

    /** Words each action takes; -1: any number (a reason), -2: checked by the action itself. */
    private static final Map<String, Integer> ARITY = Map.ofEntries(Map.entry("request", 5), Map.entry("object", 5),
            Map.entry("schedule", 0), Map.entry("reschedule", 0), Map.entry("start", 0), Map.entry("brake", -1),
            Map.entry("release", -1), Map.entry("cancel", -2), Map.entry("why", 0), Map.entry("arrive", 1),
            Map.entry("leave", 1), Map.entry("stop", 0), Map.entry("received", 1), Map.entry("fault", -1));
    /**
     * The actions of each planning contract (the setting folder's kbh_setting.P says which): a setting of objects
     * (the office) has objects and rounds, a setting of requests (the hospital) requests and schedules.
     */
    private static final Map<SettingFolder.Contract, List<String>> VERBS = Map.of(
            SettingFolder.Contract.OBJECTS, List.of("object", "start", "why", "brake", "release", "cancel", "stop",
                    "arrive", "leave", "received"),
            SettingFolder.Contract.REQUESTS, List.of("request", "schedule", "reschedule", "start", "brake", "release",
                    "cancel", "stop", "why", "arrive", "leave", "received", "fault"));

    private final Path file;
    private String kind;
    private String kindWhere;
    private SettingFolder folder;
    private Path world;
    private Path kb;
    private Path objects;
    private Path persons;
    private long timeLimitMillis = 2 * 3600_000L;
    /** "handovers confirmed": the robot waits at each hand-over for a scripted "received ID". */
    private boolean handOversConfirmed;
    private final List<ScenarioAction> actions = new ArrayList<>();
    /** Who is absent at the start, with the line that says so. */
    private final Map<String, String> absent = new java.util.LinkedHashMap<>();
    private final List<PersonSpec> walkers = new ArrayList<>();

    private ScenarioScript(Path file) {
        this.file = file;
    }

    /**
     * @return the parsed scenario
     * @throws ScenarioFileException naming file and line
     */
    public static ScenarioScript read(Path file) {
        List<String> lines;
        try {
            lines = kbh.util.TextFiles.lines(file);
        } catch (IOException e) {
            throw new ScenarioFileException(file + ": cannot read the scenario file (" + kbh.util.TextFiles.why(e) + ")");
        }
        ScenarioScript s = new ScenarioScript(file);
        for (int i = 0; i < lines.size(); i++) {
            String where = file + ":" + (i + 1);
            // "Room #3" is a name: a # starts a comment only outside quotes.
            List<String> words = LineWords.SCRIPT.split(lines.get(i)).orElseThrow(
                    () -> new ScenarioFileException(where + ": a quote is not closed"));
            if (!words.isEmpty()) {
                s.parse(words, where);
            }
        }
        if (s.kind == null) {
            throw new ScenarioFileException(file + ": no 'scenario NAME' line (NAME: "
                    + String.join(", ", SettingFolder.bundledNames()) + ")");
        }
        s.folder = s.settingFolder();
        for (ScenarioAction a : s.actions) {
            if (!VERBS.get(s.contract()).contains(a.verb())) {
                throw new ScenarioFileException(a.where() + ": '" + a.verb() + "' is not an action of the " + s.kind
                        + " scenario, whose Policy-Base plans " + s.contract().word() + " (its actions: "
                        + String.join(", ", VERBS.get(s.contract())) + ")");
            }
        }
        s.actions.sort(Comparator.comparingLong(ScenarioAction::millis)); // stable: file order within a time
        s.checkStarts();
        s.checkKindAndTimes();
        return s;
    }

    private final java.util.Map<String, String> settingWhere = new java.util.HashMap<>();

    private void parse(List<String> w, String where) {
        String key = w.get(0);
        if (java.util.Set.of("scenario", "world", "kb", "objects", "persons", "time-limit", "handovers").contains(key)) {
            String before = settingWhere.putIfAbsent(key, where);
            if (before != null) {
                throw new ScenarioFileException(where + ": a second '" + key + "' line (the first is at " + before
                        + "); give it once");
            }
        }
        switch (key) {
            case "scenario" -> {
                need(w, 2, where);
                if (w.size() != 2 || !w.get(1).matches(SettingFolder.NAME)) {
                    throw new ScenarioFileException(where + ": scenario must name a setting ("
                            + String.join(", ", SettingFolder.bundledNames()) + "), not '"
                            + String.join(" ", w.subList(1, w.size())) + "'");
                }
                kind = w.get(1);
                kindWhere = where;
            }
            case "world" -> world = resolve(need(w, 2, where).get(1), where);
            case "kb" -> kb = resolve(need(w, 2, where).get(1), where);
            case "objects" -> objects = resolve(need(w, 2, where).get(1), where);
            case "persons" -> persons = existing(resolve(need(w, 2, where).get(1), where), "persons", where);
            case "time-limit" -> timeLimitMillis = Clock.parse(need(w, 2, where).get(1), where);
            case "absent" -> need(w, 2, where).subList(1, w.size()).forEach(id -> absent.putIfAbsent(id, where));
            case "handovers" -> {
                String mode = need(w, 2, where).get(1);
                if (w.size() != 2 || !mode.equals("confirmed") && !mode.equals("immediate")) {
                    throw new ScenarioFileException(where + ": write 'handovers confirmed' (the robot waits at each"
                            + " hand-over for 'at hh:mm:ss received ID') or 'handovers immediate' (the default)");
                }
                handOversConfirmed = mode.equals("confirmed");
            }
            case "person" -> walkers.add(Walkers.parse(w, where));
            case "at" -> {
                if (w.size() < 3) {
                    throw new ScenarioFileException(where + ": write 'at hh:mm:ss VERB ...'");
                }
                long t = Clock.parse(w.get(1), where);
                String verb = w.get(2);
                Integer arity = ARITY.get(verb);
                if (arity == null) {
                    throw new ScenarioFileException(where + ": unknown action '" + verb + "'; actions are "
                            + String.join(", ", ARITY.keySet().stream().sorted().toList()));
                }
                List<String> args = w.subList(3, w.size());
                if (BY_USER.contains(verb) && args.size() == 2 && args.get(0).equals("by")) {
                    // 'at T start by p02': a user, not the operator, acts; the Policy-Base's access policy decides.
                    actions.add(new ScenarioAction(t, verb, List.copyOf(args), where));
                    return;
                }
                if (arity >= 0 && args.size() != arity) {
                    throw new ScenarioFileException(where + ": '" + verb + "' takes " + arity
                            + (arity == 1 ? " word (" : " words (")
                            + usage(verb) + "), found " + args.size());
                }
                if (verb.equals("cancel")) {
                    checkCancel(args, where);
                } else if (verb.equals("received") && !args.get(0).matches("[1-9]\\d{0,17}")) {
                    // Read now: a bad id found while the robot runs would end the robot's thread, not the file.
                    throw new ScenarioFileException(where + ": received takes a request's number (1, 2, ...), not '"
                            + kbh.util.Printable.inLine(args.get(0)) + "'");
                }
                actions.add(new ScenarioAction(t, verb, List.copyOf(args), where));
            }
            default -> throw new ScenarioFileException(where + ": unknown line '" + key
                    + "'; lines are scenario, world, kb, objects, persons, time-limit, handovers, absent, person, at");
        }
    }

    /** {@code cancel ID} (the operator) or {@code cancel ID by USER} (a user, by the Policy-Base's may_cancel/2). */
    private static void checkCancel(List<String> args, String where) {
        if (args.size() != 1 && !(args.size() == 3 && args.get(1).equals("by"))) {
            throw new ScenarioFileException(where + ": write 'cancel ID' (the operator withdraws it) or 'cancel ID by"
                    + " USER' (the user asks; the Policy-Base's may_cancel/2 decides), found " + args.size()
                    + " word(s) after cancel");
        }
        if (!args.get(0).matches("[1-9]\\d{0,17}")) {
            // Read now: a bad id found while the robot runs would end the robot's thread, not the file.
            throw new ScenarioFileException(where + ": cancel takes a request's number (1, 2, ...), not '"
                    + kbh.util.Printable.inLine(args.get(0)) + "'");
        }
    }

    private static Path existing(Path p, String what, String where) {
        if (!Files.isRegularFile(p)) {
            throw new ScenarioFileException(where + ": the " + what + " file " + p + " does not exist");
        }
        return p;
    }

    /** A run that never starts, or an office object that no round would take, is a mistake in the file. */
    private void checkStarts() {
        List<ScenarioAction> starts = actions.stream().filter(a -> a.verb().equals("start")).toList();
        if (starts.isEmpty()) {
            throw new ScenarioFileException(file + ": the scenario never says 'at hh:mm:ss start', so the robot"
                    + " would never serve; add a start line");
        }
        if (contract() == SettingFolder.Contract.OBJECTS) {
            ScenarioAction last = starts.get(starts.size() - 1);
            for (ScenarioAction a : actions) {
                if (a.verb().equals("object") && a.millis() > last.millis()) {
                    throw new ScenarioFileException(a.where() + ": the object is entered after the last start, at "
                            + last.where() + ", so no round would take it; add a start line after it");
                }
            }
        }
    }

    private void checkKindAndTimes() {
        if (contract() == SettingFolder.Contract.REQUESTS && (objects != null || persons != null)) {
            throw new ScenarioFileException(settingWhere.get(objects != null ? "objects" : "persons") + ": 'objects'"
                    + " and 'persons' are for a setting of objects (the office); a " + kind + " scenario says who"
                    + " asks for what with 'at ... request'");
        }
        for (ScenarioAction a : actions) {
            if (a.verb().equals("object")) {
                OfficeObjects.parse(a); // a malformed object is named now, not when the round would start
            }
            if (a.millis() > timeLimitMillis) {
                throw new ScenarioFileException(a.where() + ": the action comes after the scenario's time limit of "
                        + Timeline.clock(timeLimitMillis) + "; raise it with a 'time-limit hh:mm:ss' line");
            }
        }
    }

    private static String usage(String verb) {
        return switch (verb) {
            case "request" -> "requested_by service requested_for from to";
            case "object" -> "id category receiver confidential urgent";
            case "arrive", "leave" -> "person_id";
            case "received" -> "request_id";
            default -> "no words, or 'by USER' for a user who acts instead of the operator";
        };
    }

    private static List<String> need(List<String> w, int n, String where) {
        if (w.size() < n) {
            throw new ScenarioFileException(where + ": '" + w.get(0) + "' needs a value");
        }
        return w;
    }

    private Path resolve(String name, String where) {
        Path p;
        try {
            p = Path.of(name);
        } catch (java.nio.file.InvalidPathException e) {
            throw new ScenarioFileException(where + ": '" + kbh.util.Printable.inLine(name) + "' is not a file name ("
                    + e.getReason().toLowerCase(java.util.Locale.ROOT) + ")");
        }
        return p.isAbsolute() ? p : file.toAbsolutePath().getParent().resolve(p).normalize();
    }

    /** @return the setting's name, as the 'scenario' line says it (hospital, office, ...) */
    public String kind() {
        return kind;
    }

    /** @return the setting folder: the kb line's, or the bundled one the 'scenario' line names */
    public SettingFolder folder() {
        return folder;
    }

    /** @return which planning contract the setting's Policy-Base follows: which actions a scenario has */
    public SettingFolder.Contract contract() {
        return folder.contract();
    }

    /** The kb line's folder, or the bundled setting of the 'scenario' line; read before the actions are checked. */
    private SettingFolder settingFolder() {
        try {
            if (kb != null) {
                SettingFolder f = SettingFolder.read(kb);
                if (f.world() != null && !f.name().equals(kind)) {
                    throw new ScenarioFileException(kindWhere + ": the scenario is for '" + kind + "', but the kb"
                            + " folder " + kb + " is the setting '" + f.name() + "' (its kbh_setting.P); say 'scenario "
                            + f.name() + "' or give a kb folder of " + kind);
                }
                return f;
            }
            SettingFolder bundled = SettingFolder.bundled(kind);
            if (bundled == null) {
                throw new ScenarioFileException(kindWhere + ": no bundled setting '" + kind + "' (there are "
                        + String.join(", ", SettingFolder.bundledNames()) + "); give a 'kb DIR' line for another");
            }
            return bundled;
        } catch (kbh.planner.PolicyLoadException e) {
            throw new ScenarioFileException(kindWhere + ": " + e.getMessage());
        }
    }

    /** @return the world file, or null for the bundled one */
    public Path world() {
        return world;
    }

    /** @return the Policy-Base folder, or null for the bundled one */
    public Path kb() {
        return kb;
    }

    /** @return an office objects file, or null */
    public Path objects() {
        return objects;
    }

    /** @return an office persons file (person/6 facts or CSV) that replaces the Policy-Base's persons, or null */
    public Path persons() {
        return persons;
    }

    /** @return the simulated time at which the run stops whatever happens */
    public long timeLimitMillis() {
        return timeLimitMillis;
    }

    /** @return true when the robot waits at each hand-over for a scripted confirmation ("handovers confirmed") */
    public boolean handOversConfirmed() {
        return handOversConfirmed;
    }

    /** @return the actions in time order */
    public List<ScenarioAction> actions() {
        return List.copyOf(actions);
    }

    /** @return ids of people absent at the start of the run (office: from their rooms; hospital: from the wards) */
    public List<String> absent() {
        return List.copyOf(absent.keySet());
    }

    /** @return the file:line of the 'absent' line that names this person, or null */
    public String absentWhere(String id) {
        return absent.get(id);
    }

    /** @return people who walk in the world besides those of the world file */
    public List<PersonSpec> walkers() {
        return List.copyOf(walkers);
    }

    /** @return the file */
    public Path file() {
        return file;
    }
}
