package kbh.scenario;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import kbh.controller.StepObserver;
import kbh.sim.SimWorld;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestForm;
import kbh.supervisor.Timeline;

/**
 * Plays a scenario's actions into the Executive Supervisor at their
 * simulated times, as a person at the HRI Panel would. It runs on the robot
 * controller thread after each physics step and waits for each action to be
 * taken (request planned, brake applied), so the same scenario always gives
 * the same timeline: planning takes no simulated time.
 */
final class ScriptedHri implements StepObserver {
    private final Deque<ScenarioAction> pending;
    private final ExecutiveSupervisor supervisor;
    private final Timeline timeline;
    private final java.util.List<String> refusedAtTheHriPanel = new java.util.ArrayList<>();

    ScriptedHri(List<ScenarioAction> actions, ExecutiveSupervisor supervisor, Timeline timeline) {
        this.pending = new ArrayDeque<>(actions);
        this.supervisor = supervisor;
        this.timeline = timeline;
    }

    /** @return requests the HRI Panel refused before they got an id, for the final report */
    java.util.List<String> refusedAtTheHriPanel() {
        return java.util.List.copyOf(refusedAtTheHriPanel);
    }

    /** @return true when every action was played */
    boolean done() {
        return pending.isEmpty();
    }

    @Override
    public void afterStep(SimWorld sim) {
        long now = Math.round(sim.time() * 1000);
        while (!pending.isEmpty() && pending.peek().millis() <= now) {
            play(pending.poll(), now);
        }
    }

    private void play(ScenarioAction a, long now) {
        List<String> w = a.args();
        switch (a.verb()) {
            case "request" -> {
                Ack ack = supervisor.submit(new RequestForm(w.get(0), w.get(1), w.get(2), w.get(3), w.get(4))).join();
                if (!ack.accepted() && ack.requestId() == 0) {
                    timeline.add(now, "refused", "Request refused (" + a.where() + "): " + ack.message());
                    refusedAtTheHriPanel.add("request of " + a.where() + " (" + String.join(" ", w) + "): refused ("
                            + ack.message() + ")");
                }
            }
            case "schedule" -> supervisor.schedule().join();
            case "reschedule" -> supervisor.reschedule().join();
            case "start" -> supervisor.startService();
            case "brake" -> {
                if (!supervisor.brake(w.isEmpty() ? "stop requested" : String.join(" ", w)).join()) {
                    timeline.add(now, "refused", "Brake refused (" + a.where() + "): the supervisor is "
                            + supervisor.state() + ", not IN_SERVICE");
                }
            }
            case "release" -> {
                if (!supervisor.release(w.isEmpty() ? "released" : String.join(" ", w)).join()) {
                    timeline.add(now, "refused", "Release refused (" + a.where() + "): the robot is not braked");
                }
            }
            case "cancel" -> {
                long id = parseId(w.get(0), a);
                if (!supervisor.cancel(id, "the scenario")) {
                    timeline.add(now, "refused", "Cancel refused (" + a.where() + "): request " + id + " is not outstanding");
                }
            }
            default -> throw new ScenarioFileException(a.where() + ": action '" + a.verb() + "' is not for the hospital");
        }
    }

    private static long parseId(String s, ScenarioAction a) {
        try {
            return Long.parseLong(s);
        } catch (NumberFormatException e) {
            throw new ScenarioFileException(a.where() + ": request id must be a number, got '" + s + "'");
        }
    }
}
