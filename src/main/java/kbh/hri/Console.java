package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import kbh.sim.RobotState;
import kbh.supervisor.EmergencyBrake;
import kbh.util.Timeline;
import kbh.world.Place;
import kbh.world.WorldModel;

/**
 * The text-mode HRI Panel (Fig. 5.3.4-6) with the Executive Supervisor
 * front-end's buttons (Fig. 5.3.4-2) as commands: reads one command a line,
 * answers every bad line with one sentence and carries on. The office and
 * hospital consoles fill in what differs.
 */
public abstract class Console {
    /** How often the progress line is refreshed on a terminal. */
    private static final long TICK_MS = 250;

    protected final ConsoleIo io;
    protected final WorldModel world;
    /** The HRI Panel's "requested by": who is at the keyboard. */
    protected volatile String user;

    protected Console(ConsoleIo io, WorldModel world) {
        this.io = io;
        this.world = world;
    }

    // ---- what each scenario says

    /** @return the greeting, naming the scenario */
    protected abstract String banner();

    /** @return the people who may log in: id to "nurse A. Mim" */
    protected abstract Map<String, String> people();

    /** @return e.g. "request SERVICE PATIENT FROM TO" */
    /** @return the setting's request form, or null while it is not known (a remote console before log-in) */
    protected abstract RequestLine requestLine();

    /** @return how a request is typed, e.g. "request SERVICE FOR FROM TO" */
    protected final String requestUsage() {
        RequestLine line = requestLine();
        return line == null ? "request ..." : line.usage();
    }

    protected abstract void request(List<String> args);

    protected abstract void schedule();

    protected abstract void reschedule();

    protected abstract void start();

    /** @return the supervisor's emergency brake */
    protected abstract EmergencyBrake emergencyBrake();

    /** Brakes the robot through the Executive Supervisor; the thesis's Stop Service is the same with another reason. */
    protected void brake(String reason) {
        if (!emergencyBrake().brake(reason).join()) {
            io.println("the robot is already braked: say release to let it go on");
        }
    }

    /** The thesis's Stop Service: the robot halts where it is until released. */
    protected void stop() {
        brake("Stop Service by " + who());
    }

    /** Releases the brake. */
    protected void release() {
        if (!emergencyBrake().release("asked by " + who()).join()) {
            io.println("the robot is not braked");
        }
    }

    protected abstract void cancel(long id);

    /** The logged-in person confirms the hand-over of a request the robot waits at (received ID). */
    protected abstract void received(long id);

    /** Explains the plan; with a request id, that request's place in it. */
    protected abstract void why(Long requestId);

    /** brake or release with words after it: a fleet's console takes a robot's name; one robot takes none. */
    protected void robotCommand(String command, List<String> args) {
        io.println(command + " takes no arguments: say just " + command);
    }

    /** @return the lines of the status command */
    protected abstract List<String> statusLines();

    /** @return one short line for the terminal's status bar */
    protected abstract String progress();

    /** Waits until the robot is done, or for N simulated seconds ("wait", "wait 30"). */
    protected abstract void waitFor(List<String> args);

    /** @return simulated seconds since the simulation began */
    protected abstract double simSeconds();

    /** @return one line naming what is left undone when the console closes, or null */
    protected abstract String leftUndone();

    /**
     * @return what leaving now would drop, asked about before the console closes ("2 requests are not
     *         served yet: ..."), or null when leaving loses nothing
     */
    protected String leaveQuestion() {
        return null;
    }

    /** Starts the robot's threads. */
    protected abstract void activate();

    /** Stops the robot's threads. */
    protected abstract void shutdown();

    // ---- the loop

    /** Reads and carries out commands until quit or the end of input. */
    public void run() {
        io.setCompletion(this::complete);
        io.println(banner());
        // Activate after the greeting, so that the first event appears under it.
        activate();
        Thread ticker = null;
        if (io.interactive()) {
            ticker = new Thread(this::tick, "hri-progress");
            ticker.setDaemon(true);
            ticker.start();
        }
        io.println("Type help for the commands; login USER first (people lists who may).");
        try {
            LeaveQuestion leave = new LeaveQuestion();
            while (true) {
                String text = io.readLine();
                if (text == null) {
                    // A pipe's end is final; on a terminal, Ctrl-D once with work left asks first.
                    if (io.interactive() && leave.ask("end", this::leaveQuestion, "press Ctrl-D again")) {
                        continue;
                    }
                    break;
                }
                ConsoleCommands.Parsed p = ConsoleCommands.parse(text);
                if (p.error() != null) {
                    leave.reset();
                    io.println(p.error());
                } else if (p.line() != null && p.line().command().equals("quit") && p.line().args().isEmpty()) {
                    if (!leave.ask("quit", this::leaveQuestion, "say quit again")) {
                        break;
                    }
                } else if (p.line() != null) {
                    leave.reset();
                    carryOut(p.line());
                }
            }
        } finally {
            if (ticker != null) {
                ticker.interrupt();
            }
            String left = leftUndone();
            if (left != null) {
                io.println(left);
            }
            shutdown();
            io.println("[" + clock() + "] KBH console closed.");
        }
    }

    /**
     * Leaving while requests wait asks first: the same way of leaving twice in a row leaves. The question
     * names what would be left undone, so that nothing accepted is dropped without a word.
     */
    private final class LeaveQuestion {
        private String asked;

        /** @return true when the question was asked now (stay), false to leave */
        boolean ask(String how, java.util.function.Supplier<String> undone, String again) {
            if (how.equals(asked)) {
                return false;
            }
            String left = undone.get();
            if (left == null) {
                return false;
            }
            asked = how;
            io.println(left + "; " + again + " to leave anyway, or carry on");
            return true;
        }

        void reset() {
            asked = null;
        }
    }

    /** Carries out one command (quit is the loop's). */
    private void carryOut(ConsoleCommands.Line l) {
        List<String> a = l.args();
        try {
            switch (l.command()) {
                case "quit" -> io.println("quit takes no arguments: say just quit");
                case "help" -> help(a);
                case "login" -> {
                    if (a.size() != 1) {
                        io.println("login needs one user id: login USER, e.g. login " + firstPerson()
                                + " (people lists them)");
                    } else {
                        login(a.get(0));
                    }
                }
                case "request" -> {
                    if (mayAct("make a request")) {
                        request(a);
                    }
                }
                case "cancel" -> {
                    Long id = a.size() == 1 ? number(a.get(0)) : null;
                    if (id == null) {
                        io.println("cancel needs the request's number: cancel ID, e.g. cancel 2 (status lists them)");
                    } else if (mayAct("cancel a request")) {
                        cancel(id);
                    }
                }
                case "received" -> {
                    Long id = a.size() == 1 ? number(a.get(0)) : null;
                    if (id == null) {
                        io.println("received needs the request's number: received ID, e.g. received 2, when the"
                                + " robot waits at its hand-over");
                    } else if (mayAct("confirm a hand-over")) {
                        received(id);
                    }
                }
                case "wait" -> waitFor(a);
                case "brake", "release" -> {
                    if (a.isEmpty()) {
                        noArgs(l.command());
                    } else {
                        robotCommand(l.command(), a);
                    }
                }
                case "why" -> {
                    Long id = a.size() == 1 ? number(a.get(0)) : null;
                    if (a.size() > 1 || (a.size() == 1 && (id == null || id < 1))) {
                        io.println("why takes nothing or one request number: why, or why 2 (status lists them)");
                    } else {
                        why(id);
                    }
                }
                default -> {
                    if (!a.isEmpty()) {
                        io.println(l.command() + " takes no arguments: say just " + l.command());
                        return;
                    }
                    noArgs(l.command());
                }
            }
        } catch (RuntimeException e) {
            // A fault below the console (planner, robot) must not end the session: say it and go on.
            Throwable cause = e;
            while (cause instanceof java.util.concurrent.CompletionException && cause.getCause() != null) {
                cause = cause.getCause(); // the planner thread's own message, not the future's wrapping
            }
            String verb = l.command().equals("why") ? "explain the plan" : l.command();
            io.println("could not " + verb + ": " + kbh.util.Failures.describe(cause));
        }
    }

    private void noArgs(String command) {
        switch (command) {
            case "schedule" -> schedule();
            case "reschedule" -> reschedule();
            case "start" -> start();
            case "stop" -> stop();
            case "brake" -> brake("asked by " + who());
            case "release" -> release();
            case "status" -> statusLines().forEach(io::println);
            case "people" -> people().forEach((id, d) -> io.println(String.format(Locale.ROOT, "  %-8s %s%s", id, d,
                    id.equals(user) ? "  (logged in)" : "")));
            case "places" -> places();
            default -> throw new IllegalStateException("no handler for " + command);
        }
    }

    /** Logs a person in at this panel (the robot's own console: by id; a remote one asks the server). */
    protected void login(String id) {
        List<String> matches = new ArrayList<>();
        for (String known : people().keySet()) {
            if (known.equalsIgnoreCase(id)) {
                matches = List.of(known);
                break;
            }
            // A person is also found by a word of their name ("login Mim"), if only one has it.
            String[] words = people().get(known).split("[^\\p{L}\\p{N}]+");
            if (java.util.Arrays.stream(words).anyMatch(w -> w.equalsIgnoreCase(id))) {
                matches.add(known);
            }
        }
        if (matches.size() == 1) {
            user = matches.get(0);
            io.println("logged in as " + user + " (" + people().get(user) + ")");
            return;
        }
        List<String> shown = matches.isEmpty() ? peopleList() : matches.stream()
                .map(k -> k + " (" + people().get(k) + ")").toList();
        String listed = String.join(", ", shown.subList(0, Math.min(LISTED_PEOPLE, shown.size())))
                + (shown.size() > LISTED_PEOPLE ? ", and " + (shown.size() - LISTED_PEOPLE) + " more (say people)" : "");
        io.println(matches.isEmpty()
                ? "unknown user '" + kbh.util.Printable.inLine(id) + "'; the person database has: " + listed
                : "'" + kbh.util.Printable.inLine(id) + "' names " + matches.size() + " people: " + listed
                        + "; say login with the id");
    }

    /** People named in one refusal at most: the whole database on one line was unreadable. */
    private static final int LISTED_PEOPLE = 8;

    /** @return true when someone is logged in; otherwise says how to log in */
    private boolean mayAct(String what) {
        if (user == null) {
            io.println("nobody is logged in: say login USER before you " + what + ", e.g. login " + firstPerson()
                    + " (people lists who may)");
            return false;
        }
        return true;
    }

    /** @return how one place of this world may be written, for help: femaleWard, 109, "Female Ward" */
    private String placesExample() {
        Place p = placeList().stream().filter(q -> q.id() >= 0).findFirst()
                .orElse(placeList().isEmpty() ? null : placeList().get(0));
        if (p == null) {
            return "by name";
        }
        String id = String.valueOf(p.id());
        return p.name() + (p.id() < 0 || id.equals(p.name()) ? "" : ", " + id) + ", \"" + p.label() + "\"";
    }


    private void help(List<String> a) {
        if (a.isEmpty()) {
            ConsoleHelp.print(io, requestUsage(), placesExample());
            return;
        }
        String command = a.size() == 1 ? ConsoleCommands.canonical(a.get(0)) : null;
        if (command == null) {
            String guess = a.size() == 1 ? ConsoleCommands.closest(a.get(0)) : null;
            io.println("help takes nothing or one command: help, or help request"
                    + (guess != null ? " (did you mean help " + guess + "?)" : ""));
            return;
        }
        ConsoleHelp.printOne(io, command, requestUsage(), helpWords(command));
    }

    /** @return lines naming the words a command takes in this setting, for help COMMAND */
    protected List<String> helpWords(String command) {
        return switch (command) {
            case "login" -> List.of("people: " + String.join(", ", people().keySet().stream().limit(12).toList())
                    + (people().size() > 12 ? ", ... (say people)" : ""));
            case "request" -> {
                List<String> lines = new ArrayList<>(requestLine() == null ? List.of() : requestLine().help(user));
                lines.add("places: " + placesExample() + " (say places for all)");
                yield lines;
            }
            case "places" -> List.of("places: " + placesExample() + " (say places for all)");
            default -> List.of();
        };
    }

    /** @return the places of the world, for the places command */
    protected List<Place> placeList() {
        return world.places();
    }

    private void places() {
        List<Place> all = placeList();
        for (int i = 0; i < all.size(); i++) {
            Place p = all.get(i);
            Place same = aliasOf(p, all.subList(0, i));
            io.println(String.format(Locale.ROOT, "  %-22s %-5s %s%s", p.name(), p.id() >= 0 ? p.id() : "", p.label(),
                    same == null ? "" : "  (another name of " + same.name() + ": " + p.id() + " means "
                            + same.name() + ")"));
        }
    }

    /** @return the earlier place with this place's id at the same spot (the thesis's entrance and exit), or null */
    private static Place aliasOf(Place p, List<Place> earlier) {
        for (Place q : earlier) {
            if (p.id() >= 0 && q.id() == p.id() && Math.hypot(p.x() - q.x(), p.y() - q.y()) < 0.5) {
                return q;
            }
        }
        return null;
    }

    private List<String> complete(String command, int argIndex) {
        if (command.equals("login") && argIndex == 0) {
            return new ArrayList<>(people().keySet());
        }
        RequestLine line = requestLine();
        return command.equals("request") && line != null ? line.candidates(argIndex) : List.of();
    }

    private void tick() {
        while (!Thread.currentThread().isInterrupted()) {
            try {
                io.status("[" + clock() + "] " + progress() + (user == null ? "" : "   (" + user + ")"));
                Thread.sleep(TICK_MS);
            } catch (InterruptedException e) {
                return;
            } catch (RuntimeException e) {
                // The progress line is a nicety; a failure to draw it must not disturb the session.
            }
        }
    }

    // ---- helpers for the scenarios

    /** @return "at Nurses Room (x, y)" or "near Female Ward (x, y)": the nearest place, for status */
    protected String whereIs(RobotState r) {
        Place best = null;
        double bestD = Double.MAX_VALUE;
        for (Place p : world.places()) {
            double d = Math.hypot(p.x() - r.x(), p.y() - r.y());
            if (d < bestD) {
                bestD = d;
                best = p;
            }
        }
        String xy = String.format(Locale.ROOT, "(%.1f, %.1f)", r.x(), r.y());
        if (best == null) {
            return xy;
        }
        return (bestD < 0.5 ? "at " : "near ") + best.label() + " " + xy;
    }

    /** Prints a timeline event as it happens. */
    protected void printEvent(Timeline.Event e) {
        io.event("[" + e.clock() + "] " + e.text());
    }

    protected String who() {
        return user == null ? "the console" : user;
    }

    /** @return who acts at the Executive Supervisor's door: the logged-in person, or the operator */
    protected String actingUser() {
        return user == null ? kbh.supervisor.Door.OPERATOR : user;
    }

    protected String clock() {
        return Timeline.clock(Math.round(simSeconds() * 1000));
    }


    /** @return the person list for messages: "d01 (doctor A. Matin)" */
    protected List<String> peopleList() {
        List<String> out = new ArrayList<>();
        people().forEach((id, d) -> out.add(id + " (" + d + ")"));
        return out;
    }


    private String firstPerson() {
        return people().keySet().stream().findFirst().orElse("USER");
    }

    protected static Long number(String s) {
        try {
            return Long.parseLong(s.trim());
        } catch (NumberFormatException e) {
            return null;
        }
    }

}
