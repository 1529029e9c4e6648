package kbh.scenario;

import java.util.ArrayList;
import java.util.List;
import kbh.supervisor.Ack;
import kbh.supervisor.ExecutiveSupervisor;
import kbh.supervisor.RequestForm;
import kbh.util.EventKind;
import kbh.util.Timeline;

/**
 * The office secretary's desk in a scenario: the objects she entered and has not sent yet. Each start sends
 * what was entered by then as one request (a round); an object still on the desk is taken back without the
 * robot. The hospital's desk is empty.
 */
final class SecretaryDesk {
    /** An object entered at a simulated time (an objects file's at 0). */
    record Entered(long millis, RequestForm form) {
    }

    private final List<Entered> onTheDesk;

    SecretaryDesk(List<Entered> objects) {
        this.onTheDesk = new ArrayList<>(objects);
    }

    /** @return the objects entered by this time, in the order entered; they leave the desk */
    List<RequestForm> send(long millis) {
        List<RequestForm> out = new ArrayList<>();
        onTheDesk.removeIf(e -> {
            boolean due = e.millis() <= millis;
            if (due) {
                out.add(e.form());
            }
            return due;
        });
        return out;
    }

    /** @return true when the object was on the desk (entered by this time, not sent); it is taken back */
    boolean takeBack(long id, long millis) {
        return onTheDesk.removeIf(e -> e.form().id() == id && e.millis() <= millis);
    }

    /** @return true when the object was entered by this time and not sent yet */
    boolean holds(long id, long millis) {
        return onTheDesk.stream().anyMatch(e -> e.form().id() == id && e.millis() <= millis);
    }

    /**
     * Says on the timeline what a start's objects got, as the office's start says it whether one robot or a fleet
     * took them: each refused object, the secretary's request, and, when any object was refused, the refusal of the
     * whole request (as kbh plan office refuses it): nothing moves.
     *
     * @param acks each object's answer, in the order sent
     * @param report gets a line for the final report per refused object
     * @param nobodyMoved how the refusal ends: "the robot did not move", "no robot moved"
     * @return the request's refusal, or null when every object was taken
     */
    static String said(List<RequestForm> sent, List<Ack> acks, long now, Timeline timeline, List<String> report,
            String nobodyMoved) {
        List<String> refused = new ArrayList<>();
        for (int i = 0; i < sent.size(); i++) {
            RequestForm f = sent.get(i);
            Ack ack = acks.get(i);
            if (!ack.accepted()) {
                String what = "object " + f.id() + " (" + f.item().category() + " for " + f.requestedFor() + ")";
                timeline.add(now, EventKind.REFUSED, "Refused " + what + ": " + ack.message(), f.id());
                report.add(what + ": refused (" + ack.message() + ")");
                refused.add(what);
            }
        }
        timeline.add(now, EventKind.REQUEST, "The secretary requests the delivery of " + sent.size() + " object(s)");
        if (refused.isEmpty()) {
            return null;
        }
        String refusal = "the request holds " + String.join(", ", refused) + ", which the Policy-Base refuses; "
                + nobodyMoved;
        timeline.add(now, EventKind.REFUSED, ExecutiveSupervisor.REFUSED_BEFORE_MOVING + refusal);
        return refusal;
    }
}
