package kbh.scenario;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import kbh.fleet.Fleet;
import kbh.supervisor.Ack;
import kbh.supervisor.Door;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestForm;
import kbh.supervisor.RequestManager;
import kbh.util.EventKind;
import kbh.util.Timeline;

/**
 * The scripted HRI panel of a fleet's scenario: each line is played after the physics step of its time, while
 * every robot's thread waits for the next step. A request goes to the fleet; start and schedule reach every
 * robot (where the setting plans rounds, a start sends the secretary's desk to the fleet first); brake, release
 * and fault take a robot's name first (brake and release without one act on all); why says the fleet policy's
 * words for each request held, then each robot's plan explained.
 */
final class FleetHri {
    private static final List<String> VERBS = List.of("request", "object", "schedule", "start", "brake", "release",
            "fault", "why");

    private final Deque<ScenarioAction> pending;
    private final Fleet fleet;
    private final Timeline timeline;
    private final List<String> refused = new ArrayList<>();
    /** Where the setting plans rounds (the office): what the secretary entered, sent at each start; else null. */
    private final SecretaryDesk desk;

    /**
     * @param desk the secretary's desk where the setting plans rounds (the office), else null
     * @throws ScenarioFileException naming the line of a verb a fleet does not play, or of an unknown robot
     */
    FleetHri(List<ScenarioAction> actions, Fleet fleet, Timeline timeline, SecretaryDesk desk) {
        for (ScenarioAction a : actions) {
            if (!VERBS.contains(a.verb())) {
                throw new ScenarioFileException(a.where() + ": a fleet's scenario plays " + String.join(", ", VERBS)
                        + "; '" + a.verb() + "' is for one robot");
            }
            if (a.verb().equals("fault") && (a.args().isEmpty() || fleet.robot(a.args().get(0)) == null)) {
                throw new ScenarioFileException(a.where() + ": fault names a robot of the fleet first ("
                        + String.join(", ", fleet.robots().stream().map(Fleet.Member::name).toList()) + ")");
            }
        }
        // An object line is the desk's (it waits there for a start), not a line played at its time.
        this.pending = new ArrayDeque<>(actions.stream().filter(a -> !a.verb().equals("object")).toList());
        this.fleet = fleet;
        this.timeline = timeline;
        this.desk = desk;
    }

    boolean done() {
        return pending.isEmpty();
    }

    /** @return whether a release of this robot (or of all) is still to come */
    boolean releaseAhead(String robot) {
        return pending.stream().anyMatch(a -> a.verb().equals("release")
                && (a.args().isEmpty() || fleet.robot(a.args().get(0)) == null || a.args().get(0).equals(robot)));
    }

    List<String> refused() {
        return List.copyOf(refused);
    }

    void afterStep(long now) {
        while (!pending.isEmpty() && pending.peek().millis() <= now) {
            play(pending.poll(), now);
        }
    }

    private void play(ScenarioAction a, long now) {
        List<String> w = a.args();
        switch (a.verb()) {
            case "request" -> {
                Ack ack = fleet.submit(new RequestForm(w.get(0), w.get(1), w.get(2), w.get(3), w.get(4)));
                if (!ack.accepted() && ack.requestId() == 0) {
                    // A refusal with an id is the robot's, on its timeline and in its report already.
                    timeline.add(now, EventKind.REFUSED, "Request refused (" + a.where() + "): " + ack.message());
                    refused.add("request of " + a.where() + " (" + String.join(" ", w) + "): refused (" + ack.message()
                            + ")");
                }
            }
            case "schedule" -> fleet.robots().forEach(m -> m.supervisor().schedule().join());
            case "start" -> {
                if (desk != null) {
                    startRounds(a, now);
                } else {
                    fleet.robots().forEach(m -> m.supervisor().startService(Door.OPERATOR).join());
                }
            }
            case "fault" -> fleet.robot(w.get(0)).supervisor().fault(reason(w.subList(1, w.size()), "a scripted fault"));
            case "why" -> why(now);
            case "brake" -> robots(w).forEach(m -> m.supervisor().brake(Door.OPERATOR, reason(rest(w), "stop requested"))
                    .join());
            case "release" -> robots(w).forEach(m -> m.supervisor().release(Door.OPERATOR, reason(rest(w), "released"))
                    .join());
            default -> throw new IllegalStateException("unplayed verb " + a.verb());
        }
    }

    /**
     * A start where the setting plans rounds (the office): what the secretary entered by now goes to the fleet in
     * one decision, and each object to its robot's door, as a lone robot's start sends them: an object the
     * Policy-Base refuses refuses the whole request, so no robot moves, and the objects taken wait with their robots
     * for the next start. Then every robot at its start plans the round of what it carries and goes; a robot out on
     * a round keeps what it was given for its next start.
     */
    private void startRounds(ScenarioAction a, long now) {
        List<RequestForm> sent = desk.send(now);
        if (!sent.isEmpty()
                && SecretaryDesk.said(sent, fleet.submitAll(sent), now, timeline, refused, "no robot moved") != null) {
            return;
        }
        boolean anyStarted = false;
        for (Fleet.Member m : fleet.robots()) {
            ExecutiveSupervisor es = m.supervisor();
            if (es.requests().outstanding().isEmpty()) {
                es.startService().join(); // nothing to carry: it stays at its start, in service (nothing to say)
                continue;
            }
            anyStarted = true;
            if (es.roundUnderWay()) {
                // The office robot plans at its start point only: what it was given waits for its next start.
                timeline.add(now, EventKind.REFUSED, "Start refused for " + m.name() + " (" + a.where() + "): it is"
                        + " out on a round; what it was given goes out with the next start");
                continue;
            }
            if (!es.schedule().join().valid()) {
                continue; // its refusal is on its own timeline
            }
            String why = es.startService().join(); // the operator's start, as the lone office's scenario gives it
            if (why != null) {
                timeline.add(now, EventKind.REFUSED, "Start refused for " + m.name() + " (" + a.where() + "): " + why);
            }
        }
        if (!anyStarted && sent.isEmpty()) {
            timeline.add(now, EventKind.REFUSED, "Start refused (" + a.where() + "): no robot carries anything, and"
                    + " nothing waits on the secretary's desk");
        }
    }

    /**
     * The console's why, on the timeline: for each request the fleet holds, the fleet policy's last sentence on
     * it; then each robot's explanation of its own plan, by the setting's policies.
     */
    private void why(long now) {
        fleet.decisions().forEach((id, words) -> {
            RequestManager.Entry e = fleet.entry(id);
            if (e == null || e.status().outstanding()) {
                timeline.add(now, EventKind.WHY, "Why: " + words, id);
            }
        });
        for (Fleet.Member m : fleet.robots()) {
            m.supervisor().explain().join().forEach(line -> timeline.add(now, EventKind.WHY, "Why (" + m.name() + "): "
                    + line));
        }
    }

    /** The robot a line names first, or every robot. */
    private List<Fleet.Member> robots(List<String> w) {
        Fleet.Member m = w.isEmpty() ? null : fleet.robot(w.get(0));
        return m == null ? fleet.robots() : List.of(m);
    }

    private List<String> rest(List<String> w) {
        return !w.isEmpty() && fleet.robot(w.get(0)) != null ? w.subList(1, w.size()) : w;
    }

    private static String reason(List<String> words, String otherwise) {
        return words.isEmpty() ? otherwise : String.join(" ", words);
    }
}
