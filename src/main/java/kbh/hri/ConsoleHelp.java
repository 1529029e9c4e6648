package kbh.hri;

import java.util.List;
import java.util.Locale;

/** The HRI console's help: every command with its short forms and what it does. */
final class ConsoleHelp {
    private ConsoleHelp() {
    }

    /**
     * @param requestUsage how the setting's request is typed, e.g. "request SERVICE FOR FROM TO"
     * @param placesExample how places are written in this world
     */
    static void print(ConsoleIo io, String requestUsage, String placesExample) {
        io.println("Commands (short forms in brackets):");
        line(io, "login USER", "login", "who is making requests (the HRI Panel's \"requested by\")");
        line(io, requestUsage, "request", "ask the robot for a service");
        line(io, "schedule", "schedule", "let the KB Planner plan the requests (Schedule Service)");
        line(io, "reschedule", "reschedule", "plan again with new requests (Reschedule Service)");
        line(io, "start", "start", "the robot begins serving (Start Service)");
        line(io, "stop", "stop", "Stop Service: brake the robot where it is");
        line(io, "brake / release", "brake", "emergency brake on / off");
        line(io, "status", "status", "state, where the robot is, what it does, the visits ahead, the plan");
        line(io, "people / places", "people", "who may log in / where the robot can go");
        line(io, "cancel ID", "cancel", "take a request out, wherever it stands");
        line(io, "received ID", "received", "confirm the hand-over the robot waits at");
        line(io, "why", "why", "the Policy-Base's explanation of the plan");
        line(io, "wait [N]", "wait", "until the robot is done, or N simulated seconds");
        line(io, "help / quit", "quit", "this list / leave (end of input also leaves)");
        io.println("Places by name, number or label in quotes: " + placesExample + ". Tab completes.");
    }

    private static void line(ConsoleIo io, String syntax, String command, String what) {
        List<String> al = ConsoleCommands.aliases(command);
        String shortForms = al.isEmpty() ? "" : " [" + String.join(", ", al.subList(0, Math.min(2, al.size()))) + "]";
        io.println(String.format(Locale.ROOT, "  %-44s %s", syntax + shortForms, what));
    }
}
