package kbh.scenario;

import java.util.ArrayList;
import java.util.List;
import kbh.supervisor.RequestForm;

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
}
