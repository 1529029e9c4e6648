package kbh.hri;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The console's help: every command with its short forms and what it does,
 * in columns as wide as the longest form; {@code help COMMAND} explains one
 * command and the words it takes.
 */
final class ConsoleHelp {
    /** One command: how it is typed, what it does, and more about it for help COMMAND. */
    private record Entry(String command, String syntax, String what, String more) {
    }

    private ConsoleHelp() {
    }

    private static List<Entry> entries(String requestUsage) {
        return List.of(
                new Entry("login", "login USER", "who is making requests (the HRI Panel's \"requested by\")",
                        "USER is a person's id or a word of their name that only they have (login Mim); people lists them"),
                new Entry("request", requestUsage, "ask the robot for a service",
                        "the request goes to the Policy-Base, which accepts or refuses it and says why"),
                new Entry("schedule", "schedule", "let the KB Planner plan the requests (Schedule Service)",
                        "prints the plan on the timeline; why explains it"),
                new Entry("reschedule", "reschedule", "plan again with new requests (Reschedule Service)",
                        "a new request re-plans at once anyway; this shows the plan again"),
                new Entry("start", "start", "the robot begins serving (Start Service)",
                        "in the office it sends the robot out on a round with the objects entered so far"),
                new Entry("stop", "stop", "Stop Service: brake the robot where it is", "release lets it go on"),
                new Entry("brake", "brake / release", "emergency brake on / off",
                        "the robot stops at once and keeps its requests; release lets it go on; on a fleet's"
                        + " console brake ROBOT [why] and release ROBOT act on one robot, and the fleet hands on"
                        + " what another may serve"),
                new Entry("status", "status", "what the robot does now, the order it serves the requests in, each request",
                        "the order is the one the robot drives: a task under way is finished first"),
                new Entry("people", "people / places", "who may log in / where the robot can go",
                        "places shows each place's name, number and label; another name of a place is marked as such"),
                new Entry("cancel", "cancel ID", "take a request out, wherever it stands",
                        "ID is the request's number (status lists them); the Policy-Base says who may withdraw whose"),
                new Entry("received", "received ID", "confirm the hand-over the robot waits at",
                        "ID is the request's number; the robot waits only with --handovers confirmed, for the time"
                                + " the Policy-Base's handover_policy.P gives, then applies its failure action"),
                new Entry("why", "why [ID]", "the order as it runs, the last change, the Policy-Base's reasons",
                        "why ID explains one request: where it stands, its place in the order, its reasons, its ETA"),
                new Entry("wait", "wait [N]", "until the robot is done, or N simulated seconds",
                        "Ctrl-C stops a wait; the robot carries on"),
                new Entry("help", "help [COMMAND]", "this list, or more about one command", "help request, help why"),
                new Entry("quit", "quit", "leave",
                        "with requests not served it asks first: quit again (or Ctrl-D twice) leaves"));
    }

    /**
     * @param requestUsage how the setting's request is typed, e.g. "request SERVICE FOR FROM TO"
     * @param placesExample how places are written in this world
     */
    static void print(ConsoleIo io, String requestUsage, String placesExample) {
        List<Entry> all = entries(requestUsage);
        List<String> forms = new ArrayList<>();
        int width = 0;
        for (Entry e : all) {
            String f = e.syntax() + shortForms(e.command());
            forms.add(f);
            width = Math.max(width, f.length());
        }
        io.println("Commands (short forms in brackets; help COMMAND says more):");
        for (int i = 0; i < all.size(); i++) {
            io.println(String.format(Locale.ROOT, "  %-" + width + "s  %s", forms.get(i), all.get(i).what()));
        }
        io.println("Places by name, number or label in quotes: " + placesExample + ". Tab completes.");
    }

    /**
     * help COMMAND: its forms, what it does and more, then the words it takes.
     *
     * @param words lines about the words the command takes in this setting (services, people...), or none
     */
    static void printOne(ConsoleIo io, String command, String requestUsage, List<String> words) {
        for (Entry e : entries(requestUsage)) {
            if (e.command().equals(command) || (command.equals("release") && e.command().equals("brake"))
                    || (command.equals("places") && e.command().equals("people"))) {
                io.println("  " + e.syntax() + shortForms(command) + ": " + e.what());
                io.println("  " + e.more());
                words.forEach(w -> io.println("  " + w));
                return;
            }
        }
        throw new IllegalArgumentException("no help for " + command);
    }

    private static String shortForms(String command) {
        List<String> al = ConsoleCommands.aliases(command);
        return al.isEmpty() ? "" : " [" + String.join(", ", al.subList(0, Math.min(2, al.size()))) + "]";
    }
}
