package kbh.scenario;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import kbh.controller.StepObserver;
import kbh.service.ExecutivePlan;
import kbh.sim.SimWorld;
import kbh.supervisor.Ack;
import kbh.supervisor.CancelResult;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.HandOverResult;
import kbh.supervisor.RequestForm;
import kbh.util.Timeline;

/**
 * Plays a scenario's actions into the Executive Supervisor at their
 * simulated times, as a person at the HRI Panel would. It runs on the robot
 * controller thread after each physics step and waits for each action to be
 * taken (request planned, brake applied), so the same scenario always gives
 * the same timeline: planning takes no simulated time. In the office the
 * secretary sends the objects entered by then, schedules and starts a round
 * at each start time.
 */
final class ScriptedHri implements StepObserver {
    private final Deque<ScenarioAction> pending;
    private final ExecutiveSupervisor supervisor;
    private final Timeline timeline;
    private final SecretaryDesk desk;
    private final Attendance attendance;
    private final List<String> refusedAtTheHriPanel = new ArrayList<>();
    private String refusal;

    /**
     * @param desk the objects the office's secretary enters, sent at each start (empty in the hospital)
     * @param attendance how arrive and leave lines change the Policy-Base's attendance facts
     */
    ScriptedHri(List<ScenarioAction> actions, ExecutiveSupervisor supervisor, Timeline timeline, SecretaryDesk desk,
            Attendance attendance) {
        this.pending = new ArrayDeque<>(actions.stream().filter(a -> !a.verb().equals("object")).toList());
        this.supervisor = supervisor;
        this.timeline = timeline;
        this.desk = desk;
        this.attendance = attendance;
    }

    /** @return requests the HRI Panel refused before they got an id, for the final report */
    List<String> refusedAtTheHriPanel() {
        return List.copyOf(refusedAtTheHriPanel);
    }

    /** @return why the Policy-Base refused a round before the robot moved, or null */
    String refusal() {
        return refusal;
    }

    /** @return true when a scripted release is still to come (a brake may then be lifted) */
    boolean releaseAhead() {
        return pending.stream().anyMatch(a -> a.verb().equals("release"));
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
        String actor = actor(a);
        switch (a.verb()) {
            case "request" -> submit(new RequestForm(w.get(0), w.get(1), w.get(2), w.get(3), w.get(4)), a, now);
            case "schedule" -> allowed(supervisor.schedule(actor).join(), a, now);
            case "reschedule" -> allowed(supervisor.reschedule(actor).join(), a, now);
            case "start" -> start(a, now);
            // The console's why, on the timeline: the Policy-Base's explanation of the plan in force.
            case "why" -> supervisor.explain().join().forEach(line -> timeline.add(now, kbh.util.EventKind.WHY, "Why: " + line));
            case "brake" -> {
                Boolean done = allowed(supervisor.brake(actor, w.isEmpty() ? "stop requested" : String.join(" ", w))
                        .join(), a, now);
                if (Boolean.FALSE.equals(done)) {
                    timeline.add(now, kbh.util.EventKind.REFUSED, "Brake refused (" + a.where() + "): the supervisor is "
                            + supervisor.state() + ", not IN_SERVICE");
                }
            }
            case "release" -> {
                Boolean done = allowed(supervisor.release(actor, w.isEmpty() ? "released" : String.join(" ", w))
                        .join(), a, now);
                if (Boolean.FALSE.equals(done)) {
                    timeline.add(now, kbh.util.EventKind.REFUSED, "Release refused (" + a.where() + "): the robot is not braked");
                }
            }
            case "stop" -> {
                // The thesis's Stop Service, as the console's stop: the robot halts where it is until released.
                Boolean done = allowed(supervisor.stopService(actor).join(), a, now);
                if (Boolean.FALSE.equals(done)) {
                    timeline.add(now, kbh.util.EventKind.REFUSED, "Stop refused (" + a.where() + "): the supervisor is "
                            + supervisor.state() + ", not IN_SERVICE");
                }
            }
            case "cancel" -> cancel(a, now);
            // A fault from the script: the robot halts and brakes, as a failing drive would make it.
            case "fault" -> supervisor.fault(w.isEmpty() ? "a scripted fault" : String.join(" ", w));
            case "arrive", "leave" -> {
                boolean present = a.verb().equals("arrive");
                supervisor.changeKnowledge(attendance.change(w.get(0), present)).join();
                timeline.add(now, kbh.util.EventKind.ATTENDANCE, attendance.text(w.get(0), present));
            }
            case "received" -> {
                long id = parseId(w.get(0), a);
                HandOverResult done = allowed(supervisor.confirmHandOver(kbh.supervisor.Door.OPERATOR, id,
                        "the scenario"), a, now);
                if (done != null && done != HandOverResult.CONFIRMED) {
                    timeline.add(now, kbh.util.EventKind.REFUSED, "Received refused (" + a.where() + "): the robot is not waiting at a"
                            + " hand-over of request " + id + (supervisor.confirmsHandOvers() ? ""
                            : " (the scenario has no 'handovers confirmed' line)"), id);
                }
            }
            default -> throw new ScenarioFileException(a.where() + ": action '" + a.verb() + "' is not for this setting");
        }
    }

    /** @return who acts in a line: the user of 'by USER' after a command, or the operator */
    private static String actor(ScenarioAction a) {
        List<String> w = a.args();
        boolean byUser = w.size() == 2 && w.get(0).equals("by") && ScenarioScript.BY_USER.contains(a.verb());
        return byUser ? w.get(1) : kbh.supervisor.Door.OPERATOR;
    }

    /**
     * @return the command's own answer, or null when the door refused it: the refusal is on the timeline in the
     *     door's sentence, and in the final report
     */
    private <T> T allowed(kbh.supervisor.Door.Answer<T> answer, ScenarioAction a, long now) {
        if (answer.allowed()) {
            return answer.value();
        }
        String verb = Character.toUpperCase(a.verb().charAt(0)) + a.verb().substring(1);
        timeline.add(now, kbh.util.EventKind.REFUSED, verb + " refused (" + a.where() + "): " + answer.refusal().sentence());
        refusedAtTheHriPanel.add(a.verb() + " of " + a.where() + ": refused (" + answer.refusal().sentence() + ")");
        return null;
    }

    /**
     * Start: the door is asked once, before the desk sends anything (a refused start leaves what the secretary
     * entered on the desk); what the start then does (send, schedule, start) is that one decision's.
     */
    private void start(ScenarioAction a, long now) {
        kbh.supervisor.Door.Refusal no = supervisor.door().command(actor(a), "start");
        if (no != null) {
            allowed(new kbh.supervisor.Door.Answer<>(null, no), a, now);
            return;
        }
        List<RequestForm> sent = desk.send(now);
        if (!sent.isEmpty()) {
            List<Ack> acks = new ArrayList<>();
            for (RequestForm f : sent) {
                acks.add(supervisor.submit(f).join());
            }
            String whole = SecretaryDesk.said(sent, acks, now, timeline, refusedAtTheHriPanel, "the robot did not move");
            if (whole != null) {
                refusal = whole;
                return;
            }
        }
        if (supervisor.plansRounds() && supervisor.roundUnderWay()) {
            // The office robot plans at its start point only: what was sent waits there for the next start.
            timeline.add(now, kbh.util.EventKind.REFUSED, "Start refused (" + a.where() + "): the robot is out on a round; what"
                    + " waits goes out with the next start");
            return;
        }
        if (!sent.isEmpty()) {
            ExecutivePlan plan = supervisor.schedule().join();
            if (!plan.valid()) {
                refusal = plan.refusal();
                return;
            }
        }
        String why = supervisor.startService().join();
        if (why != null) {
            refusal = why;
            timeline.add(now, kbh.util.EventKind.REFUSED, "Start refused (" + a.where() + "): " + why);
        }
    }

    /** {@code cancel ID}: the operator withdraws it; {@code cancel ID by USER}: the user asks, the Policy-Base decides. */
    private void cancel(ScenarioAction a, long now) {
        long id = parseId(a.args().get(0), a);
        String user = a.args().size() == 3 ? a.args().get(2) : null;
        if (desk.holds(id, now)) {
            if (user == null) {
                desk.takeBack(id, now);
                timeline.add(now, kbh.util.EventKind.CANCELLED, "Object " + id + " taken back from the secretary's desk before it"
                        + " went out", id);
            } else {
                timeline.add(now, kbh.util.EventKind.REFUSED, "Cancel refused (" + a.where() + "): object " + id + " is still on the"
                        + " secretary's desk, not a request; 'cancel " + id + "' takes it back", id);
            }
            return;
        }
        CancelResult r = user == null ? supervisor.cancelAsOperator(id, "the scenario").join()
                : supervisor.cancel(id, user).join();
        if (r != CancelResult.CANCELLED) {
            timeline.add(now, kbh.util.EventKind.REFUSED, "Cancel refused (" + a.where() + "): " + switch (r) {
                case UNKNOWN -> "there is no request " + id;
                case NOT_ALLOWED -> "the Policy-Base's may_cancel/2 does not let " + supervisor.describeUser(user)
                        + " (" + user + ") withdraw request " + id;
                default -> "request " + id + " is not outstanding";
            }, id);
        }
    }

    private void submit(RequestForm form, ScenarioAction a, long now) {
        Ack ack = supervisor.submit(form).join();
        if (!ack.accepted() && ack.requestId() == 0) {
            timeline.add(now, kbh.util.EventKind.REFUSED, "Request refused (" + a.where() + "): " + ack.message());
            refusedAtTheHriPanel.add("request of " + a.where() + " (" + String.join(" ", a.args()) + "): refused ("
                    + ack.message() + ")");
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
